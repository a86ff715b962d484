#include "vochart/io/generator_spec.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "vochart/core/units.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "yaml_reader.hpp"

namespace vochart::io {

namespace {

// A number (min = max) or [min, max], times `scale`.
ValueRange read_range(const YamlReader& r, const char* key, ValueRange fallback,
                      double scale = 1.0) {
  if (!r.has(key)) return fallback;
  if (r.node()[key].IsSequence()) {
    const std::vector<double> v = r.numbers(key);
    r.require(v.size() == 2, key, "expected a number or [min, max]");
    r.require(v[0] <= v[1], key, "the minimum must not exceed the maximum");
    return {v[0] * scale, v[1] * scale};
  }
  const double x = r.number(key) * scale;
  return {x, x};
}

// A speed range given in m/s or in knots, not both.
ValueRange read_speed(const YamlReader& r, const char* mps_key, const char* kn_key,
                      ValueRange fallback) {
  if (r.has(mps_key) && r.has(kn_key)) {
    r.fail_at(r.node()[kn_key], kn_key,
              std::string("give either ") + mps_key + " or " + kn_key + ", not both");
  }
  const ValueRange v = r.has(kn_key) ? read_range(r, kn_key, fallback, kMpsPerKnot)
                                     : read_range(r, mps_key, fallback);
  r.require(v.min > 0.0, r.has(kn_key) ? kn_key : mps_key, "speeds must be positive");
  return v;
}

// A whole count or [min, max] of counts.
std::pair<std::size_t, std::size_t> read_counts(const YamlReader& r, const char* key,
                                                std::size_t lo, std::size_t hi, std::size_t limit) {
  const ValueRange v = read_range(r, key, {static_cast<double>(lo), static_cast<double>(hi)});
  const bool whole = v.min >= 0.0 && v.min == std::floor(v.min) && v.max == std::floor(v.max);
  r.require(whole && v.max <= static_cast<double>(limit), key,
            "expected whole numbers from 0 to " + std::to_string(limit));
  return {static_cast<std::size_t>(v.min), static_cast<std::size_t>(v.max)};
}

std::vector<EncounterType> read_types(const YamlReader& r) {
  if (!r.has("types")) return every_encounter_type();
  const std::vector<EncounterType> all = every_encounter_type();
  std::vector<EncounterType> out;
  for (const YamlReader& item : r.sequence("types")) {
    if (!item.node().IsScalar()) item.fail("expected an encounter type");
    const std::string name = item.node().Scalar();
    const auto type = encounter_from_name(name);
    if (name == "mixed") {
      out.insert(out.end(), all.begin(), all.end());
    } else if (!type || *type == EncounterType::None) {
      item.fail("unknown encounter type '" + name +
                "' (known: HO, CR-GW, CR-SO, OT-GW, OT-SO, mixed)");
    } else {
      out.push_back(*type);
    }
  }
  r.require(!out.empty(), "types", "name at least one encounter type");
  return out;
}

bool file_name_safe(const std::string& name) {
  return !name.empty() && name.front() != '.' && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
           c == '_' || c == '.';
  });
}

void read_ships(const YamlReader& r, GeneratorSpec& g) {
  std::tie(g.min_targets, g.max_targets) = read_counts(r, "targets", 1, 1, 50);
  if (r.has("own_ship")) {
    const YamlReader own = r.child("own_ship");
    own.expect_map({"speed_kn", "speed_mps", "course_deg"});
    g.own_speed_mps = read_speed(own, "speed_mps", "speed_kn", g.own_speed_mps);
    g.own_course_deg = read_range(own, "course_deg", g.own_course_deg);
  }
  g.target_speed_mps = read_speed(r, "target_speed_mps", "target_speed_kn", g.target_speed_mps);
  g.overtaken_speed_ratio = read_range(r, "overtaken_speed_ratio", g.overtaken_speed_ratio);
  r.require(g.overtaken_speed_ratio.min > 0.0 && g.overtaken_speed_ratio.max < 1.0,
            "overtaken_speed_ratio",
            "must lie between 0 and 1: the ship the own ship overtakes is slower");
  g.overtaking_speed_ratio = read_range(r, "overtaking_speed_ratio", g.overtaking_speed_ratio);
  r.require(g.overtaking_speed_ratio.min > 1.0, "overtaking_speed_ratio",
            "must be greater than 1: a ship overtaking the own ship is faster");
}

void read_geometry(const YamlReader& r, GeneratorSpec& g) {
  g.radius_m = r.number_or("safety_radius_m", g.radius_m);
  r.require(g.radius_m > 0.0, "safety_radius_m", "must be greater than 0");
  const char* below_r =
      "must lie from 0 to below safety_radius_m, so that every target is a "
      "collision or near-collision course";
  g.dcpa_m = read_range(r, "dcpa_m", g.dcpa_m);
  r.require(g.dcpa_m.min >= 0.0 && g.dcpa_m.max < g.radius_m, "dcpa_m", below_r);
  g.tcpa_s = read_range(r, "tcpa_s", g.tcpa_s);
  r.require(g.tcpa_s.min > 0.0 && g.tcpa_s.max <= 86400.0, "tcpa_s",
            "must be positive and at most a day");
  g.start_range_m = read_range(r, "start_range_m", g.start_range_m);
  r.require(g.start_range_m.max > 2.0 * g.radius_m, "start_range_m",
            "the largest start range must exceed 2 R");
  if (r.has("static_hazards")) {
    const YamlReader h = r.child("static_hazards");
    h.expect_map({"count", "dcpa_m", "tcpa_s"});
    std::tie(g.min_static, g.max_static) = read_counts(h, "count", 1, 1, 50);
    g.static_dcpa_m = read_range(h, "dcpa_m", g.static_dcpa_m);
    h.require(g.static_dcpa_m.min >= 0.0 && g.static_dcpa_m.max < g.radius_m, "dcpa_m", below_r);
    g.static_tcpa_s = read_range(h, "tcpa_s", g.static_tcpa_s);
    h.require(g.static_tcpa_s.min > 0.0 && g.static_tcpa_s.max <= 86400.0, "tcpa_s",
              "must be positive and at most a day");
  }
  g.after_cpa_s = r.number_or("after_cpa_s", g.after_cpa_s);
  r.require(g.after_cpa_s >= 0.0, "after_cpa_s", "must not be negative");
  g.duration_s = r.number_or("duration_s", g.duration_s);
  const double latest = std::max(g.tcpa_s.max, g.max_static > 0 ? g.static_tcpa_s.max : 0.0);
  r.require(!r.has("duration_s") || g.duration_s > latest, "duration_s",
            "must be longer than the latest TCPA");
}

}  // namespace

GeneratorSpec load_generator_spec_text(std::string_view text, const std::string& file_label,
                                       const std::filesystem::path& folder) {
  const YAML::Node root = parse_yaml_document(text, file_label);
  const YamlReader r(root, file_label, "");
  r.expect_map({"name", "seed", "count", "types", "targets", "own_ship", "target_speed_kn",
                "target_speed_mps", "overtaken_speed_ratio", "overtaking_speed_ratio",
                "safety_radius_m", "dcpa_m", "tcpa_s", "start_range_m", "static_hazards",
                "after_cpa_s", "duration_s", "sector_margin_deg", "base"});
  GeneratorSpec g;
  g.name = r.text_or("name", g.name);
  r.require(file_name_safe(g.name), "name",
            "letters, digits, '.', '-' and '_' only, not starting with '.' (it names files)");
  // Files are <name>-NNN.yaml; a scenario's output folder keeps 100 characters of its name.
  r.require(g.name.size() <= 100, "name", "at most 100 characters (it names files)");
  g.seed = r.whole_or("seed", g.seed);
  const unsigned long long count = r.whole_or("count", g.count);
  r.require(count >= 1 && count <= 10000, "count", "must be from 1 to 10000");
  g.count = static_cast<std::size_t>(count);
  g.types = read_types(r);
  read_ships(r, g);
  read_geometry(r, g);
  if (r.has("base")) {
    const std::filesystem::path base = folder / r.text("base");
    std::error_code ec;
    r.require(std::filesystem::is_regular_file(base, ec), "base",
              "cannot open the base scenario " + base.string());
    g.base = load_scenario_file(base);
  }
  g.sector_margin_deg = r.number_or("sector_margin_deg", g.sector_margin_deg);
  r.require(g.sector_margin_deg >= 0.0 && g.sector_margin_deg < g.base.colreg.head_on_sector_deg,
            "sector_margin_deg",
            "must be at least 0 and below the head-on sector (colreg." +
                std::string("head_on_sector_deg of the base scenario)"));
  return g;
}

GeneratorSpec load_generator_spec_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the generator spec");
  std::ostringstream text;
  text << in.rdbuf();
  return load_generator_spec_text(text.str(), file.string(), file.parent_path());
}

}  // namespace vochart::io
