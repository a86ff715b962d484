#include "vochart/io/sweep_spec.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>
#include <set>

#include "scenario_file.hpp"
#include "vochart/io/overrides.hpp"
#include "yaml_reader.hpp"

namespace vochart::io {

namespace {

SpecMark mark_of(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null() || m.line < 0) return {};
  return {m.line + 1, m.column + 1};
}

bool is_whole(const std::string& s) {
  return !s.empty() && s.size() <= 19 && s.find_first_not_of("0123456789") == std::string::npos;
}

std::uint64_t whole_at(const YamlReader& item) {
  const YAML::Node& n = item.node();
  if (!n.IsScalar() || !is_whole(n.Scalar()))
    item.fail(
        "expected a whole number from 0 to 9999999999999999999 (a seed of 19 digits at most)");
  return std::stoull(n.Scalar());
}

void read_scenarios(const YamlReader& r, const std::filesystem::path& folder, SweepSpec& s) {
  if (!r.has("scenarios")) r.fail_at(r.node(), "scenarios", "missing: name the scenarios to run");
  s.scenarios_mark = mark_of(r.node()["scenarios"]);
  const YAML::Node list = r.node()["scenarios"];
  std::vector<YamlReader> items;
  if (list.IsScalar()) {
    items.push_back(r.child("scenarios"));
  } else {
    items = r.sequence("scenarios");
  }
  r.require(!items.empty(), "scenarios", "name at least one scenario file or folder");
  for (const YamlReader& item : items) {
    if (!item.node().IsScalar() || item.node().Scalar().empty())
      item.fail("expected a scenario file, a folder, `embedded` or `embedded:<file name>`");
    const std::string text = item.node().Scalar();
    if (const auto fault = text_fault(text, false))
      item.fail("a path must be UTF-8 on one line without control characters: " + fault->what);
    std::string path = text;
    if (text != "embedded" && text.rfind("embedded:", 0) != 0) {
      const std::filesystem::path p(text);
      path = p.is_absolute() ? p.lexically_normal().string()
                             : (folder / p).lexically_normal().string();
    }
    s.scenarios.push_back({path, mark_of(item.node())});
  }
}

void read_seeds(const YamlReader& r, SweepSpec& s) {
  if (!r.has("seeds")) {
    s.seeds = {1};
    return;
  }
  const YamlReader seeds = r.child("seeds");
  const YAML::Node& n = seeds.node();
  if (n.IsMap()) {
    seeds.expect_map({"from", "count"});
    if (!seeds.has("count")) seeds.fail_at(n, "count", "missing: how many seeds");
    const unsigned long long from = seeds.whole_or("from", 1);
    const unsigned long long count = seeds.whole_or("count", 0);
    seeds.require(count >= 1 && count <= kMaxSweepSeeds, "count",
                  "must be from 1 to " + std::to_string(kMaxSweepSeeds));
    // A scenario's seed has at most 19 digits, as the files and runs.csv write it.
    constexpr unsigned long long kMaxSeed = 9'999'999'999'999'999'999ULL;
    seeds.require(from <= kMaxSeed - (count - 1), "from",
                  "the last seed, from + count - 1, must not pass 9999999999999999999");
    s.seed_range = {from, count};
    s.seeds.reserve(count);
    for (unsigned long long k = 0; k < count; ++k) s.seeds.push_back(from + k);
    return;
  }
  std::vector<YamlReader> items;
  if (n.IsScalar()) {
    items.push_back(seeds);
  } else {
    items = r.sequence("seeds");
  }
  r.require(!items.empty(), "seeds", "name at least one seed");
  r.require(items.size() <= kMaxSweepSeeds, "seeds",
            "at most " + std::to_string(kMaxSweepSeeds) + " seeds");
  std::set<std::uint64_t> seen;
  for (const YamlReader& item : items) {
    const std::uint64_t seed = whole_at(item);
    if (!seen.insert(seed).second) item.fail("seed " + std::to_string(seed) + " is listed twice");
    s.seeds.push_back(seed);
  }
}

SweepValue value_at(const YamlReader& item) {
  const YAML::Node& n = item.node();
  if (!n.IsScalar() || n.Scalar().empty())
    item.fail("expected a value (a number or a word), as --set takes it");
  if (const auto fault = text_fault(n.Scalar(), false))
    item.fail("a value must be UTF-8 on one line without control characters: " + fault->what);
  return {n.Scalar(), mark_of(n)};
}

// A varied key: a list of values, one value, or (with sample:) {min, max, integer}.
SweepParameter read_parameter(const YamlReader& vary, const YAML::Node& key,
                              const YAML::Node& value, bool sampled) {
  SweepParameter p;
  p.path = key.Scalar();
  p.mark = mark_of(key);
  const YamlReader here = vary.child(p.path.c_str());
  const std::string probe = p.path + "=0";
  try {
    parse_set_override(probe, "vary:");
  } catch (const InputError& e) {
    // The message starts with the origin, "vary: <probe>: ", which the location replaces.
    const std::string what = e.what();
    const std::size_t origin = std::string("vary: ").size() + probe.size() + 2;
    vary.fail_at(key, p.path, what.size() > origin ? what.substr(origin) : what);
  }
  if (p.path == "seed") vary.fail_at(key, p.path, "vary seeds with `seeds:`, not here");
  if (value.IsMap()) {
    if (!sampled)
      vary.fail_at(value, p.path, "a range {min, max} needs `sample:` (a grid takes a list)");
    here.expect_map({"min", "max", "integer"});
    p.min = here.number("min");
    p.max = here.number("max");
    here.require(*p.min <= *p.max, "max", "must not be below min");
    if (here.has("integer")) {
      const YAML::Node flag = value["integer"];
      here.require(flag.IsScalar() && (flag.Scalar() == "true" || flag.Scalar() == "false"),
                   "integer", "expected true or false");
      p.integer = flag.Scalar() == "true";
    }
    here.require(!p.integer || (std::ceil(*p.min) <= std::floor(*p.max)), "integer",
                 "no whole number lies in [min, max]");
    return p;
  }
  if (value.IsScalar()) {
    p.values.push_back(value_at(here));
    return p;
  }
  std::set<std::string> seen;
  for (const YamlReader& item : vary.sequence(p.path.c_str())) {
    SweepValue v = value_at(item);
    if (!seen.insert(v.text).second) item.fail("the value '" + v.text + "' is listed twice");
    p.values.push_back(std::move(v));
  }
  if (p.values.empty()) vary.fail_at(value, p.path, "give at least one value");
  return p;
}

void read_vary(const YamlReader& r, SweepSpec& s) {
  if (r.has("sample")) {
    const YamlReader sample = r.child("sample");
    sample.expect_map({"count", "seed"});
    if (!sample.has("count")) sample.fail_at(sample.node(), "count", "missing: how many draws");
    const unsigned long long count = sample.whole_or("count", 0);
    sample.require(count >= 1 && count <= kMaxSweepParameterSets, "count",
                   "must be from 1 to " + std::to_string(kMaxSweepParameterSets));
    s.sample = SweepSample{static_cast<std::size_t>(count), sample.whole_or("seed", 1)};
  }
  if (!r.has("vary")) {
    r.require(!s.sample, "sample", "sample: draws the keys of `vary:`, which is missing");
    return;
  }
  const YamlReader vary = r.child("vary");
  if (!vary.node().IsMap()) vary.fail("expected a mapping of scenario keys to values");
  std::set<std::string> seen;
  double grid = 1.0;
  for (const auto& entry : vary.node()) {
    if (!entry.first.IsScalar()) vary.fail_at(entry.first, "", "a key must be a scenario path");
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) vary.fail_at(entry.first, key, "duplicate key");
    s.parameters.push_back(read_parameter(vary, entry.first, entry.second, s.sample.has_value()));
    grid *= static_cast<double>(std::max<std::size_t>(1, s.parameters.back().values.size()));
  }
  vary.require(!s.parameters.empty(), "", "name at least one scenario key to vary");
  if (!s.sample) {
    r.require(
        grid <= static_cast<double>(kMaxSweepParameterSets), "vary",
        fmt::format("the grid has {:.0f} points; the limit is {}", grid, kMaxSweepParameterSets));
  }
}

void read_check(const YamlReader& r, SweepSpec& s) {
  if (!r.has("check")) return;
  const YamlReader c = r.child("check");
  c.expect_map({"max_violation_rate", "statistic", "colreg"});
  s.check_given = true;
  s.check.max_violation_rate = c.number_or("max_violation_rate", 0.0);
  c.require(s.check.max_violation_rate >= 0.0 && s.check.max_violation_rate <= 1.0,
            "max_violation_rate", "must lie from 0 to 1 (a fraction of the cell's runs)");
  const std::string statistic = c.text_or("statistic", "rate");
  c.require(statistic == "rate" || statistic == "wilson_upper", "statistic",
            "expected `rate` or `wilson_upper` (the upper bound of the Wilson 95 % interval)");
  s.check.wilson_upper = statistic == "wilson_upper";
  if (c.has("colreg")) {
    const std::string flag = c.text("colreg");
    c.require(flag == "true" || flag == "false", "colreg", "expected true or false");
    s.check.colreg = flag == "true";
  }
}

std::string stem_of(const std::string& file) {
  std::string name = std::filesystem::path(file).filename().string();
  for (const char* ext : {".sweep.yaml", ".yaml", ".yml"}) {
    const std::string e(ext);
    if (name.size() > e.size() && name.compare(name.size() - e.size(), e.size(), e) == 0) {
      return name.substr(0, name.size() - e.size());
    }
  }
  return name.empty() ? "sweep" : name;
}

// Uniform in [0, 1) from the top 53 bits: the same numbers wherever mt19937_64 is the engine.
double unit_uniform(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

}  // namespace

SweepSpec load_sweep_spec_text(std::string_view text, const std::string& file_label,
                               const std::filesystem::path& folder) {
  check_scenario_text(text, file_label);
  const YAML::Node root = parse_yaml_document(text, file_label);
  const YamlReader r(root, file_label, "");
  r.expect_map({"name", "title", "scenarios", "seeds", "vary", "sample", "check",
                "record_interval_s", "worst_listed"});
  SweepSpec s;
  s.file = file_label;
  s.text = std::string(text);
  s.name = r.has("name") ? r.name("name") : stem_of(file_label);
  s.title = r.text_or("title", "Sweep " + s.name);
  read_scenarios(r, folder, s);
  read_seeds(r, s);
  read_vary(r, s);
  read_check(r, s);
  // An earlier spec's key: runs now record no instants and their COLREG columns are exact.
  r.require(!r.has("record_interval_s"), "record_interval_s",
            "is no longer read: a sweep's runs record no instants, and the COLREG review is "
            "worked out while each run is sailed; remove the key");
  const unsigned long long worst = r.whole_or("worst_listed", s.worst_listed);
  r.require(worst >= 1 && worst <= 1000, "worst_listed", "must be from 1 to 1000");
  s.worst_listed = static_cast<std::size_t>(worst);
  return s;
}

SweepSpec load_sweep_spec_file(const std::filesystem::path& file) {
  return load_sweep_spec_text(read_scenario_file(file), file.string(), file.parent_path());
}

std::vector<std::vector<std::string>> parameter_sets(const SweepSpec& spec) {
  std::vector<std::vector<std::string>> sets;
  const std::size_t n = spec.parameters.size();
  if (spec.sample) {
    std::mt19937_64 engine(spec.sample->seed);
    for (std::size_t k = 0; k < spec.sample->count; ++k) {
      std::vector<std::string> set;
      for (const SweepParameter& p : spec.parameters) {
        const double u = unit_uniform(engine);
        if (!p.min) {
          const auto i = static_cast<std::size_t>(u * static_cast<double>(p.values.size()));
          set.push_back(p.values[std::min(i, p.values.size() - 1)].text);
        } else if (p.integer) {
          const double lo = std::ceil(*p.min), hi = std::floor(*p.max);
          set.push_back(fmt::format("{:.0f}", std::min(hi, lo + std::floor(u * (hi - lo + 1)))));
        } else {
          set.push_back(fmt::format("{:.6g}", *p.min + u * (*p.max - *p.min)));
        }
      }
      sets.push_back(std::move(set));
    }
    return sets;
  }
  std::vector<std::size_t> index(n, 0);
  for (;;) {
    std::vector<std::string> set;
    for (std::size_t j = 0; j < n; ++j) set.push_back(spec.parameters[j].values[index[j]].text);
    sets.push_back(std::move(set));
    std::size_t j = n;
    while (j > 0 && ++index[j - 1] == spec.parameters[j - 1].values.size()) index[--j] = 0;
    if (j == 0) return sets;
  }
}

bool is_sweep_spec_name(const std::filesystem::path& file) {
  const std::string name = file.filename().string();
  const std::string ext = ".sweep.yaml";
  return name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0;
}

}  // namespace vochart::io
