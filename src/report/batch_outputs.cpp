#include "vochart/report/batch_outputs.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "colreg_section.hpp"
#include "mustache.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/report/colreg_text.hpp"
#include "vochart/report/html_text.hpp"
#include "vochart/report/narrative.hpp"
#include "vochart/report/page_safety.hpp"

namespace vochart::report {

namespace {

std::string violations_text(const SimResult& r) {
  const Verdict& v = r.verdict;
  if (v.numerical_failure) return "numerical failure";
  std::string out;
  for (std::size_t i : v.violated) out += (out.empty() ? "" : ", ") + r.scenario.targets[i].name;
  if (v.no_admissible_s > 0.0) out += std::string(out.empty() ? "" : "; ") + "no admissible course";
  return out.empty() ? "none" : out;
}

}  // namespace

namespace {

// `text` with every XML 1.0 misfit replaced by U+FFFD.
std::string xml_characters(std::string_view text) {
  std::string out;
  std::uint32_t code = 0;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = decode_utf8(text, i, code);
    const bool xml_char = n > 0 && (code == '\t' || code == '\n' || code == '\r' ||
                                    (code >= 0x20 && code <= 0xD7FF) ||
                                    (code >= 0xE000 && code <= 0xFFFD) || code >= 0x10000);
    out.append(xml_char ? text.substr(i, n) : std::string_view("\xEF\xBF\xBD"));
    i += n > 0 ? n : 1;
  }
  return out;
}

}  // namespace

std::string xml_escape(std::string_view raw) { return markup_escaped(xml_characters(raw)); }

std::string render_index_page(const std::vector<BatchEntry>& entries, const Templates& templates,
                              const std::string& title, const std::string& tool_version) {
  std::size_t failed = 0;
  Data rows{Data::type::list};
  for (const BatchEntry& e : entries) {
    const SimResult& r = *e.result;
    const bool pass = r.verdict.pass();
    failed += pass ? 0 : 1;
    Data row;
    row.set("name", r.scenario.name);
    row.set("title", r.scenario.title);
    row.set("href", e.folder + "/index.html");
    row.set("targets", std::to_string(r.scenario.targets.size()));
    if (!r.verdict.tightest) {
      row.set("closest", "–");
    } else {
      const std::size_t i = *r.verdict.tightest;
      row.set("closest", fmt::format("{} {:.0f} / {:.0f} m", r.scenario.targets[i].name,
                                     r.outcomes[i].min_distance_m, r.scenario.targets[i].radius_m));
    }
    row.set("violations", violations_text(r));
    row.set("colreg", colreg_cell(r));
    row.set("colreg_class", r.colreg.failures() > 0 ? "fail" : "pass");
    row.set("verdict_class", pass ? "pass" : "fail");
    row.set("verdict_word", verdict_status_name(r.verdict.status));
    if (!e.thumbnail_data_uri.empty()) {
      row.set("thumbnail", e.thumbnail_data_uri);
      const char label = r.keyframes.empty() ? 'a' : r.keyframes.back().label;
      row.set("thumbnail_href", fmt::format("{}/frame-{}.png", e.folder, label));
      row.set("thumbnail_alt", fmt::format("key frame ({}) of {}", label, r.scenario.name));
    }
    rows.push_back(row);
  }
  Data data;
  data.set("style", templates.style);
  data.set("title", title);
  data.set("tool_version", tool_version);
  data.set("count", std::to_string(entries.size()));
  data.set("failed", std::to_string(failed));
  data.set("verdict", failed == 0
                          ? "pass: every scenario kept every target outside R"
                          : fmt::format("fail: {} of {} scenarios failed", failed, entries.size()));
  data.set("verdict_class", failed == 0 ? "pass" : "fail");
  data.set("scenarios", rows);
  return with_script_hashes(render_template(templates.index_page, data, "index.html.mustache"));
}

std::string junit_xml(const std::vector<BatchEntry>& entries, bool with_times) {
  std::size_t failures = 0;
  double total = 0.0;
  std::string cases;
  for (const BatchEntry& e : entries) {
    const SimResult& r = *e.result;
    const bool pass = r.verdict.pass();
    const std::string verdict = verdict_text(r);
    total += e.run_time_s;
    cases += fmt::format("    <testcase classname=\"vochart.scenario\" name=\"{}\" file=\"{}\"{}",
                         xml_escape(r.scenario.name), xml_escape(e.origin),
                         with_times ? fmt::format(" time=\"{:.3f}\"", e.run_time_s) : "");
    cases += ">\n" + colreg_junit_properties(r);
    if (pass) {
      cases +=
          fmt::format("      <system-out>{}</system-out>\n    </testcase>\n", xml_escape(verdict));
    } else {
      ++failures;
      cases += fmt::format(
          "      <failure message=\"{}\" type=\"safety\">{}</failure>\n    </testcase>\n",
          xml_escape(verdict), xml_escape(violations_text(r)));
    }
  }
  const std::string time = with_times ? fmt::format(" time=\"{:.3f}\"", total) : "";
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<testsuites name=\"vochart\" tests=\"{0}\" failures=\"{1}\"{2}>\n"
      "  <testsuite name=\"vochart scenarios\" tests=\"{0}\" failures=\"{1}\" errors=\"0\"{2}>\n"
      "{3}  </testsuite>\n</testsuites>\n",
      entries.size(), failures, time, cases);
}

std::string batch_summary_json(const std::vector<BatchEntry>& entries,
                               const std::string& tool_version) {
  nlohmann::ordered_json scenarios = nlohmann::ordered_json::array();
  std::size_t failed = 0;
  for (const BatchEntry& e : entries) {
    const SimResult& r = *e.result;
    const bool pass = r.verdict.pass();
    const std::string verdict = verdict_text(r);
    failed += pass ? 0 : 1;
    nlohmann::ordered_json targets = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < r.outcomes.size(); ++i) {
      targets.push_back(
          {{"name", r.scenario.targets[i].name},
           {"min_distance_m", std::round(r.outcomes[i].min_distance_m * 1000.0) / 1000.0},
           {"radius_m", r.scenario.targets[i].radius_m},
           {"violated", r.outcomes[i].violated}});
      if (i < r.colreg.targets.size()) {
        targets.back()["encounter"] = std::string(encounter_name(r.colreg.targets[i].encounter()));
        targets.back()["colreg_failed"] = r.colreg.targets[i].failures();
      }
    }
    scenarios.push_back(
        {{"scenario", r.scenario.name},
         {"file", e.origin},
         {"folder", e.folder},
         {"seed", r.scenario.seed},
         {"verdict", verdict_status_name(r.verdict.status)},
         {"verdict_text", verdict},
         {"colreg", {{"checks", r.colreg.checks()}, {"failed", r.colreg.failures()}}},
         {"targets", targets}});
  }
  const nlohmann::ordered_json doc{{"tool", {{"name", "vochart"}, {"version", tool_version}}},
                                   {"scenarios_total", entries.size()},
                                   {"scenarios_failed", failed},
                                   {"scenarios", scenarios}};
  return doc.dump(2) + "\n";
}

}  // namespace vochart::report
