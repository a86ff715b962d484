#include "vochart/report/time_text.hpp"

#include <catch2/catch.hpp>
#include <string>

using vochart::report::with_time_text;

namespace {

const std::string kMinus = "\xE2\x88\x92";

}  // namespace

TEST_CASE("sentences written in plain seconds get every time rewritten", "[report][time]") {
  CHECK(with_time_text("first action for TS1 at 118 s, with TCPA 742 s (late: ample time needs ≥ "
                       "300 s); course altered 33° within 120 s") ==
        "first action for TS1 at 1 min 58 s (118 s), with TCPA 12 min 22 s (742 s) (late: ample "
        "time needs ≥ 5 min 00 s (300 s)); course altered 33° within 2 min 00 s (120 s)");
  CHECK(with_time_text("TCPA -30 s, range 900 m") == "TCPA " + kMinus + "30 s, range 900 m");
  CHECK(with_time_text("at 12.5 s.") == "at 13 s.");
  CHECK(with_time_text("at 45 s") == "at 45 s");
  CHECK(with_time_text("kept course and speed; TS2 passed at 1382 m") ==
        "kept course and speed; TS2 passed at 1382 m");
  CHECK(with_time_text("3 seeds, 2 ships, v1.5 s, TS2 60 s") ==
        "3 seeds, 2 ships, v1.5 s, TS2 "
        "1 min 00 s (60 s)");
  CHECK(with_time_text("") == "");
  CHECK(with_time_text("600 s") == "10 min 00 s (600 s)");
}
