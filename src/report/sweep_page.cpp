#include "vochart/report/sweep_page.hpp"

#include <fmt/format.h>

#include <cmath>

#include "figure_data.hpp"
#include "mustache.hpp"
#include "vochart/report/batch_outputs.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/page_safety.hpp"

namespace vochart::report {

namespace {

// A parameter's path as a column header, escaped, with a break opportunity after each "." and
// before each "[" (avoidance.<wbr>margin_deg, targets<wbr>[0].<wbr>speed_kn): a long path
// wraps in its column instead of widening the table.
std::string breakable_path(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == '[') out += "<wbr>";
    out += markup_escaped(std::string_view(&c, 1));
    if (c == '.') out += "<wbr>";
  }
  return out;
}

std::string number(double x, int decimals) {
  return std::isfinite(x) ? fmt::format("{:.{}f}", x, decimals) : "–";
}

std::string seeds_text(const io::SweepSpec& spec) {
  if (spec.seed_range) {
    const auto [from, count] = *spec.seed_range;
    return count == 1 ? fmt::format("seed {}", from)
                      : fmt::format("{} seeds ({}–{})", count, from, from + count - 1);
  }
  return fmt::format("{} seed{}", spec.seeds.size(), spec.seeds.size() == 1 ? "" : "s");
}

std::size_t scenario_count(const io::SweepSummary& s) {
  std::size_t n = 0;
  std::string last;
  for (const io::SweepCellSummary& c : s.cells) {
    if (n == 0 || c.file != last) ++n;  // the first cell counts, whatever its file is called
    last = c.file;
  }
  return n;
}

Data cell_row(const io::SweepCellSummary& c) {
  Data row;
  row.set("cell", std::to_string(c.cell));
  row.set("scenario", c.scenario);
  row.set("values", list_of(c.values, [](const std::string& v) { return Data("value", v); }));
  row.set("runs", std::to_string(c.runs));
  row.set("violated", std::to_string(c.violated));
  row.set("rate", c.violation_rate ? number(*c.violation_rate, 4) : "–");
  row.set("wilson",
          c.runs > 0 ? fmt::format("[{:.4f}, {:.4f}]", c.wilson.low, c.wilson.high) : "–");
  row.set("ratios", list_of(c.closest_ratio, [](double q) { return Data("value", number(q, 3)); }));
  row.set("distance", number(c.min_distance_m[0], 1));
  row.set("numerical", std::to_string(c.numerical_failures));
  row.set("colreg", std::to_string(c.colreg_failed));
  row.set("row_class", c.violated > 0 || c.numerical_failures > 0 ? "violated" : "");
  if (c.check_pass) {
    row.set("check", *c.check_pass ? "pass" : "fail");
    row.set("check_class", *c.check_pass ? "pass" : "fail");
    row.set("check_text", c.check_text);
  }
  return row;
}

std::string verdict_line(const io::SweepSummary& s, std::size_t violated, std::size_t numerical) {
  std::string text = fmt::format("{} of {} runs entered a safety circle", violated, s.runs);
  if (numerical > 0) text += fmt::format("; {} failed numerically", numerical);
  if (s.checked) {
    text = (s.cells_failed == 0
                ? "check passed: "
                : fmt::format("check failed in {} of {} cells: ", s.cells_failed, s.cells.size())) +
           text;
  }
  return text;
}

}  // namespace

std::string render_sweep_page(const SweepPage& page, const Templates& templates) {
  const io::SweepSummary& s = *page.summary;
  const io::SweepSpec& spec = *s.spec;
  std::size_t violated = 0, numerical = 0;
  for (const io::SweepCellSummary& c : s.cells) {
    violated += c.violated;
    numerical += c.numerical_failures;
  }
  Data data;
  data.set("style", templates.style);
  data.set("title", spec.title);
  data.set("tool_version", s.tool_version);
  data.set("spec_file", spec.file);
  data.set("runs", std::to_string(s.runs));
  data.set("runs_total", std::to_string(s.runs_total));
  if (s.shard_count > 1) data.set("shard", fmt::format("{}/{}", s.shard_index, s.shard_count));
  data.set("cell_count", std::to_string(s.cells.size()));
  data.set("scenario_count", std::to_string(scenario_count(s)));
  data.set("set_count", std::to_string(s.cells.empty() ? 0 : s.cells.size() / scenario_count(s)));
  data.set("seed_text", seeds_text(spec));
  const bool bad = (s.checked && s.cells_failed > 0) || (!s.checked && (violated + numerical) > 0);
  data.set("verdict", verdict_line(s, violated, numerical));
  data.set("verdict_class", bad ? "fail" : "pass");
  data.set("checked", s.checked);
  data.set("parameters", list_of(spec.parameters, [](const io::SweepParameter& p) {
             return Data("path_html", breakable_path(p.path));
           }));
  data.set("cells", list_of(s.cells, cell_row));
  Data figures{Data::type::list};
  for (std::size_t i = 0; i < page.figures.size(); ++i)
    figures.push_back(figure_data(page.figures[i], fmt::format("figure-{}", i + 1)));
  data.set("figures", figures);
  Data worst{Data::type::list};
  for (std::size_t i = 0; i < s.worst.size(); ++i) {
    const io::SweepWorstRun& w = s.worst[i];
    Data row;
    row.set("rank", std::to_string(i + 1));
    row.set("run", std::to_string(w.run));
    row.set("scenario", w.scenario);
    row.set("seed", std::to_string(w.seed));
    row.set("verdict", w.verdict);
    row.set("tightest", w.tightest_target);
    row.set("distance", number(w.min_distance_m, 1));
    row.set("ratio", number(w.closest_ratio, 4));
    row.set("command", w.command);
    row.set("row_class", w.verdict == "pass" ? "" : "violated");
    worst.push_back(row);
  }
  data.set("worst", worst);
  Data frames{Data::type::list};
  for (std::size_t i = 0; i < page.worst_keyframes.size(); ++i) {
    const Figure& f = page.worst_keyframes[i];
    if (!f.data_uri.empty()) frames.push_back(figure_data(f, fmt::format("worst-{}", i + 1)));
  }
  data.set("keyframes", frames);
  return with_script_hashes(render_template(templates.sweep_page, data, "sweep.html.mustache"));
}

std::string sweep_junit_xml(const io::SweepSummary& s) {
  const io::SweepSpec& spec = *s.spec;
  std::string cases;
  for (const io::SweepCellSummary& c : s.cells) {
    std::string name = c.scenario;
    for (std::size_t j = 0; j < c.values.size(); ++j)
      name += " " + spec.parameters[j].path + "=" + c.values[j];
    cases += fmt::format("    <testcase classname=\"vochart.sweep.{}\" name=\"{}\" file=\"{}\">\n",
                         xml_escape(spec.name), xml_escape(name), xml_escape(c.file));
    cases += fmt::format(
        "      <properties>\n"
        "        <property name=\"runs\" value=\"{}\"/>\n"
        "        <property name=\"violated\" value=\"{}\"/>\n"
        "        <property name=\"violation_rate\" value=\"{}\"/>\n"
        "        <property name=\"wilson_95_high\" value=\"{}\"/>\n"
        "        <property name=\"closest_ratio_min\" value=\"{}\"/>\n"
        "      </properties>\n",
        c.runs, c.violated, c.violation_rate ? number(*c.violation_rate, 6) : "",
        c.runs > 0 ? number(c.wilson.high, 6) : "", number(c.closest_ratio[0], 4));
    if (c.check_pass.value_or(true)) {
      cases += fmt::format("      <system-out>{}</system-out>\n    </testcase>\n",
                           xml_escape(c.check_text));
    } else {
      cases += fmt::format(
          "      <failure message=\"{}\" type=\"violation-rate\">{}</failure>\n    </testcase>\n",
          xml_escape(c.check_text), xml_escape(c.check_text));
    }
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"vochart\" tests=\"{0}\" failures=\"{1}\">\n"
      "  <testsuite name=\"vochart sweep {2}\" tests=\"{0}\" failures=\"{1}\" errors=\"0\">\n"
      "{3}  </testsuite>\n</testsuites>\n",
      s.cells.size(), s.cells_failed, xml_escape(spec.name), cases);
}

}  // namespace vochart::report
