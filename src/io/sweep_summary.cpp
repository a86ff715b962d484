#include "vochart/io/sweep_summary.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "json_numbers.hpp"
#include "vochart/core/errors.hpp"

namespace vochart::io {

namespace {

using nlohmann::ordered_json;

ordered_json number_or_null(double x, int decimals) {
  return std::isfinite(x) ? ordered_json(rounded(x, decimals)) : ordered_json(nullptr);
}

ordered_json quantiles(const SweepQuantiles& q, int decimals) {
  return {{"min", number_or_null(q[0], decimals)},
          {"p5", number_or_null(q[1], decimals)},
          {"median", number_or_null(q[2], decimals)},
          {"max", number_or_null(q[3], decimals)}};
}

ordered_json spec_json(const SweepSpec& s) {
  ordered_json scenarios = ordered_json::array();
  for (const SweepScenarioEntry& e : s.scenarios) scenarios.push_back(e.path);
  ordered_json seeds;
  if (s.seed_range) {
    seeds = {{"from", s.seed_range->first}, {"count", s.seed_range->second}};
  } else {
    seeds = s.seeds;
  }
  ordered_json vary = ordered_json::object();
  for (const SweepParameter& p : s.parameters) {
    if (p.min) {
      vary[p.path] = {{"min", *p.min}, {"max", *p.max}, {"integer", p.integer}};
    } else {
      ordered_json values = ordered_json::array();
      for (const SweepValue& v : p.values) values.push_back(v.text);
      vary[p.path] = values;
    }
  }
  ordered_json doc{{"file", s.file},         {"name", s.name}, {"title", s.title},
                   {"scenarios", scenarios}, {"seeds", seeds}, {"vary", vary}};
  doc["sample"] = s.sample ? ordered_json{{"count", s.sample->count}, {"seed", s.sample->seed}}
                           : ordered_json(nullptr);
  doc["check"] = {{"max_violation_rate", s.check.max_violation_rate},
                  {"statistic", s.check.wilson_upper ? "wilson_upper" : "rate"},
                  {"colreg", s.check.colreg}};
  return doc;
}

}  // namespace

std::string sweep_summary_json(const SweepSummary& summary) {
  const SweepSpec& spec = *summary.spec;
  ordered_json parameters = ordered_json::array();
  for (const SweepParameter& p : spec.parameters) parameters.push_back(p.path);
  ordered_json cells = ordered_json::array();
  std::size_t violated = 0, numerical = 0;
  for (const SweepCellSummary& c : summary.cells) {
    violated += c.violated;
    numerical += c.numerical_failures;
    ordered_json values = ordered_json::object();
    for (std::size_t j = 0; j < c.values.size(); ++j) values[spec.parameters[j].path] = c.values[j];
    ordered_json cell{{"cell", c.cell},
                      {"scenario", c.scenario},
                      {"file", c.file},
                      {"parameters", values},
                      {"runs", c.runs},
                      {"violated", c.violated},
                      {"failed", c.failed},
                      {"numerical_failures", c.numerical_failures},
                      {"no_admissible", c.no_admissible},
                      {"colreg_failed", c.colreg_failed}};
    cell["violation_rate"] =
        c.violation_rate ? ordered_json(rounded(*c.violation_rate, 6)) : ordered_json(nullptr);
    cell["wilson_95"] = c.runs > 0 ? ordered_json{{"low", rounded(c.wilson.low, 6)},
                                                  {"high", rounded(c.wilson.high, 6)}}
                                   : ordered_json(nullptr);
    cell["min_distance_m"] = quantiles(c.min_distance_m, 3);
    cell["closest_ratio"] = quantiles(c.closest_ratio, 4);
    if (summary.checked) {
      cell["check"] = {{"verdict", c.check_pass.value_or(false) ? "pass" : "fail"},
                       {"text", c.check_text}};
    }
    cells.push_back(std::move(cell));
  }
  ordered_json worst = ordered_json::array();
  for (const SweepWorstRun& w : summary.worst) {
    worst.push_back({{"run", w.run},
                     {"cell", w.cell},
                     {"scenario", w.scenario},
                     {"seed", w.seed},
                     {"verdict", w.verdict},
                     {"tightest_target", w.tightest_target},
                     {"min_distance_m", number_or_null(w.min_distance_m, 3)},
                     {"radius_m", number_or_null(w.radius_m, 3)},
                     {"closest_ratio", number_or_null(w.closest_ratio, 4)},
                     {"command", w.command}});
  }
  ordered_json doc{
      {"tool", {{"name", "vochart"}, {"version", summary.tool_version}}},
      {"study", spec.name},
      {"title", spec.title},
      {"shard", summary.shard_count > 1
                    ? ordered_json{{"index", summary.shard_index}, {"count", summary.shard_count}}
                    : ordered_json(nullptr)},
      {"runs_total", summary.runs_total},
      {"runs", summary.runs},
      {"violated", violated},
      {"numerical_failures", numerical},
      {"parameters", parameters},
      {"cells", cells},
      {"worst_runs", worst},
      {"spec", spec_json(spec)},
  };
  if (summary.checked) {
    doc["check"] = {{"cells_failed", summary.cells_failed},
                    {"verdict", summary.cells_failed == 0 ? "pass" : "fail"}};
  }
  return doc.dump(2) + "\n";
}

std::string sweep_manifest_json(const SweepManifest& m) {
  const ordered_json doc{{"written_by", "vochart sweep"},
                         {"tool_version", m.tool_version},
                         {"spec_file", m.spec_file},
                         {"spec_text", m.spec_text},
                         {"shard", {{"index", m.shard_index}, {"count", m.shard_count}}},
                         {"runs_total", m.runs_total},
                         {"runs", m.runs}};
  return doc.dump(2) + "\n";
}

SweepManifest read_sweep_manifest(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot read; not a folder vochart sweep wrote");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    const ordered_json doc = ordered_json::parse(text.str());
    if (doc.at("written_by") != "vochart sweep") throw InputError("");
    SweepManifest m;
    m.tool_version = doc.at("tool_version").get<std::string>();
    m.spec_file = doc.at("spec_file").get<std::string>();
    m.spec_text = doc.at("spec_text").get<std::string>();
    m.shard_index = doc.at("shard").at("index").get<std::size_t>();
    m.shard_count = doc.at("shard").at("count").get<std::size_t>();
    m.runs_total = doc.at("runs_total").get<std::size_t>();
    m.runs = doc.at("runs").get<std::size_t>();
    if (m.shard_count == 0 || m.shard_index >= m.shard_count) throw InputError("");
    return m;
  } catch (const std::exception&) {
    throw InputError(file.string() + ": not a sweep manifest vochart wrote (or a damaged one)");
  }
}

}  // namespace vochart::io
