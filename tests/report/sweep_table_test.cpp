// The sweep page's table of cells: parameter paths that wrap at their dots, one line per cell,
// and a box of its own to scroll in (header and key columns kept in view), so a wide study does
// not widen the page.
#include <catch2/catch.hpp>
#include <string>

#include "report/report_fixture.hpp"
#include "vochart/io/sweep_summary.hpp"
#include "vochart/report/sweep_page.hpp"
#include "vochart/report/templates.hpp"

using namespace vochart;
using Catch::Matchers::Contains;
using vochart::test::count_of;

TEST_CASE("the sweep table breaks parameter paths at their dots and scrolls in its own box",
          "[report][sweep]") {
  io::SweepSpec spec;
  spec.title = "a study";
  for (const char* path : {"avoidance.margin_deg", "targets[0].speed_kn", "a<b&c"})
    spec.parameters.push_back({path, {}, {}, {}, {}, false});
  io::SweepSummary summary;
  summary.spec = &spec;
  for (std::size_t i = 0; i < 3; ++i) {
    io::SweepCellSummary cell;
    cell.cell = i;
    cell.scenario = "s" + std::to_string(i);
    cell.values = {"1.0", "5", "x"};
    summary.cells.push_back(cell);
  }
  report::SweepPage page;
  page.summary = &summary;
  const std::string html = report::render_sweep_page(page, report::load_templates(std::nullopt));

  CHECK_THAT(html, Contains("<th rowspan=\"2\">avoidance.<wbr>margin_deg</th>"));
  CHECK_THAT(html, Contains("<th rowspan=\"2\">targets<wbr>[0].<wbr>speed_kn</th>"));
  CHECK_THAT(html, Contains("<th rowspan=\"2\">a&lt;b&amp;c</th>"));  // escaped, markup only added
  // The table sits in its scroll box, its header in a <thead> of its own.
  const auto box = html.find("<div class=\"table-wide\">");
  REQUIRE(box != std::string::npos);
  CHECK(html.find("<table>", box) == box + std::string("<div class=\"table-wide\">\n").size());
  CHECK(count_of(html, "<thead>") == 1);
  // Every row's cell number and scenario are the key columns that stay in view.
  CHECK(count_of(html, "<td class=\"num key cell\">") == 3);
  CHECK(count_of(html, "<td class=\"key\">s") == 3);
  CHECK_THAT(html, Contains("#cells thead { position: sticky; top: 0;"));
  CHECK_THAT(html, Contains(".table-wide { overflow: auto;"));
}
