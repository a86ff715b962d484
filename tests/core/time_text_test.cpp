#include "vochart/core/time_text.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

using vochart::compact_time_text;
using vochart::time_text;

namespace {

const std::string kMinus = "\xE2\x88\x92";

// The parts of "[−]M min SS s ([−]N s)" or "[−]H h MM min SS s ([−]N s)", read back with sscanf
// (not with the formatter's own code): false when the text has neither form.
struct Clock {
  bool negative = false;
  long h = 0, min = 0, s = 0, total = 0;
  int min_digits = 0, s_digits = 0;
};
bool read_clock(std::string text, Clock& c) {
  c.negative = text.rfind(kMinus, 0) == 0;
  if (c.negative) text.erase(0, kMinus.size());
  const auto minus_in_brackets = text.find("(" + kMinus);
  if (c.negative != (minus_in_brackets != std::string::npos)) return false;
  if (c.negative) text.erase(minus_in_brackets + 1, kMinus.size());
  char min_text[8] = {}, s_text[8] = {};
  char tail = 0;
  if (std::sscanf(text.c_str(), "%ld h %7s min %7s s (%ld s%c", &c.h, min_text, s_text, &c.total,
                  &tail) == 5 &&
      tail == ')') {
  } else if (c.h = 0; std::sscanf(text.c_str(), "%7s min %7s s (%ld s%c", min_text, s_text,
                                  &c.total, &tail) == 4 &&
                      tail == ')') {
  } else {
    return false;
  }
  c.min = std::stol(min_text);
  c.s = std::stol(s_text);
  c.min_digits = static_cast<int>(std::string(min_text).size());
  c.s_digits = static_cast<int>(std::string(s_text).size());
  return true;
}

}  // namespace

TEST_CASE("times are written one way: seconds below a minute, minutes and seconds above",
          "[core][time]") {
  CHECK(time_text(0.0) == "0 s");
  CHECK(time_text(45.0) == "45 s");
  CHECK(time_text(45.4) == "45 s");
  CHECK(time_text(59.4) == "59 s");
  CHECK(time_text(59.96) == "1 min 00 s (60 s)");  // rounded first: 59.96 s is 60 s
  CHECK(time_text(60.0) == "1 min 00 s (60 s)");
  CHECK(time_text(122.8) == "2 min 03 s (123 s)");
  CHECK(time_text(123.0) == "2 min 03 s (123 s)");
  CHECK(time_text(685.0) == "11 min 25 s (685 s)");
  CHECK(time_text(3599.4) == "59 min 59 s (3599 s)");
  CHECK(time_text(3599.6) == "1 h 00 min 00 s (3600 s)");
  CHECK(time_text(3600.0) == "1 h 00 min 00 s (3600 s)");
  CHECK(time_text(172801.0) == "48 h 00 min 01 s (172801 s)");
}

TEST_CASE("times below ten seconds keep a tenth when it is not whole", "[core][time]") {
  CHECK(time_text(2.5) == "2.5 s");
  CHECK(time_text(0.1) == "0.1 s");
  CHECK(time_text(9.94) == "9.9 s");
  CHECK(time_text(9.96) == "10 s");
  CHECK(time_text(3.02) == "3 s");
  CHECK(time_text(0.04) == "0 s");
}

TEST_CASE("negative times carry a minus sign on both numbers and no time is ever −0",
          "[core][time]") {
  CHECK(time_text(-45.0) == kMinus + "45 s");
  CHECK(time_text(-123.0) == kMinus + "2 min 03 s (" + kMinus + "123 s)");
  CHECK(time_text(-2.5) == kMinus + "2.5 s");
  CHECK(time_text(-0.04) == "0 s");
  CHECK(time_text(-0.0) == "0 s");
}

TEST_CASE("a time that is not a number is a dash, as a missing value", "[core][time]") {
  CHECK(time_text(std::numeric_limits<double>::quiet_NaN()) == "–");
  CHECK(time_text(std::numeric_limits<double>::infinity()) == "–");
  CHECK(time_text(-std::numeric_limits<double>::infinity()) == "–");
  CHECK_FALSE(time_text(1e300).empty());  // beyond any run: still text, no overflow
}

TEST_CASE("every time from −2 h to 2 h reads back as its rounded seconds", "[core][time]") {
  std::mt19937_64 random(2015);
  std::uniform_real_distribution<double> any(-7200.0, 7200.0);
  for (int i = 0; i < 4000; ++i) {
    const double t_s = i < 200 ? i * 0.5 - 50.0 : any(random);  // every half second near 0 too
    const std::string text = time_text(t_s);
    INFO(t_s << " s -> " << text);
    const long whole = std::lround(std::fabs(t_s));
    if (whole < 60) {
      CHECK(text.find("min") == std::string::npos);
      CHECK(text.size() >= 3);
      CHECK(text.substr(text.size() - 2) == " s");
      continue;
    }
    Clock c;
    REQUIRE(read_clock(text, c));
    CHECK(c.negative == (t_s < 0));
    CHECK(c.total == whole);
    CHECK(c.h * 3600 + c.min * 60 + c.s == whole);
    CHECK(c.s < 60);
    CHECK(c.s_digits == 2);
    CHECK(c.min < 60);
    CHECK(c.min_digits == (c.h > 0 ? 2 : c.min < 10 ? 1 : 2));
    CHECK((c.h > 0) == (whole >= 3600));
  }
}

TEST_CASE("the compact time of a figure cell is the full time without the seconds in brackets",
          "[core][time]") {
  CHECK(compact_time_text(0.0) == "0 s");
  CHECK(compact_time_text(2.5) == "2.5 s");
  CHECK(compact_time_text(45.4) == "45 s");
  CHECK(compact_time_text(59.96) == "1 min 00 s");
  CHECK(compact_time_text(1799.6) == "30 min 00 s");
  CHECK(compact_time_text(-123.0) == kMinus + "2 min 03 s");
  CHECK(compact_time_text(3600.0) == "1 h 00 min 00 s");
  CHECK(compact_time_text(std::numeric_limits<double>::quiet_NaN()) == "–");
  // The same rule everywhere: whatever the value, the compact text is the full text up to its
  // bracket, and below a minute (no bracket) the two are equal.
  std::mt19937_64 random(62288);
  std::uniform_real_distribution<double> any(-20000.0, 20000.0);
  for (int i = 0; i < 3000; ++i) {
    const double t_s = i < 300 ? i * 0.35 - 50.0 : any(random);
    const std::string full = time_text(t_s), compact = compact_time_text(t_s);
    INFO(t_s << " s -> " << full << " / " << compact);
    const std::size_t bracket = full.find(" (");
    CHECK(compact == full.substr(0, bracket));
    CHECK((bracket == std::string::npos) == (std::lround(std::fabs(t_s)) < 60));
  }
}
