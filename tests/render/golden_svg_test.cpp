// Golden SVGs of scenario 1's key frames, byte-compared. To re-approve after an intended change:
//   VOCHART_APPROVE=1 build/<dir>/tests/tests_render "[golden]"
// (or scripts/approve-goldens.sh), then look at the new files before committing them.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/display_list.hpp"
#include "support/paths.hpp"
#include "support/runs.hpp"
#include "vochart/chart/keyframe_chart.hpp"
#include "vochart/render/cairo_render.hpp"

using namespace vochart;

namespace {

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "line 12, column 40: expected '…' got '…'" for the first difference, or empty when equal.
std::string first_difference(const std::string& expected, const std::string& actual) {
  if (expected == actual) return {};
  std::size_t at = 0;
  while (at < expected.size() && at < actual.size() && expected[at] == actual[at]) ++at;
  const std::size_t line =
      static_cast<std::size_t>(
          std::count(expected.begin(), expected.begin() + static_cast<std::ptrdiff_t>(at), '\n')) +
      1;
  const std::size_t line_start = expected.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t from = line_start == std::string::npos ? 0 : line_start + 1;
  auto line_of = [&](const std::string& s) {
    return s.substr(from, std::min<std::size_t>(s.find('\n', from) - from, 160));
  };
  std::ostringstream msg;
  msg << "first difference at byte " << at << " (line " << line << ", column " << at - from + 1
      << ")\n  golden: " << line_of(expected) << "\n  actual: " << line_of(actual)
      << "\n  sizes: golden " << expected.size() << ", actual " << actual.size() << " bytes";
  return msg.str();
}

}  // namespace

TEST_CASE("scenario 1's key frames match the approved SVGs byte for byte", "[render][golden]") {
  const SimResult& run = test::paper_run(1);
  const bool approve = std::getenv("VOCHART_APPROVE") != nullptr;
  REQUIRE(run.keyframes.size() == 4);
  for (const KeyFrame& f : run.keyframes) {
    const std::string svg =
        render::render_svg(chart::build_keyframe(run, f), chart::palette("day"));
    const std::filesystem::path golden =
        std::filesystem::path(vochart::test::source_dir()) / "tests/golden" /
        (std::string("tian2015-scenario1-frame-") + f.label + ".svg");
    if (approve) {
      std::ofstream(golden, std::ios::binary) << svg;
      WARN("approved " << golden.string());
      continue;
    }
    INFO(golden.string() << " (re-approve: VOCHART_APPROVE=1 tests_render \"[golden]\")");
    REQUIRE(std::filesystem::exists(golden));
    const std::string diff = first_difference(read_file(golden), svg);
    INFO(diff);
    CHECK(diff.empty());
  }
}
