#include "sweep_plan.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

#include "embedded.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/io/scenario_writer.hpp"
#include "vochart/pipeline/inputs.hpp"
#include "vochart/sim/simulator.hpp"

namespace vochart::pipeline {

namespace {

// Error lines kept before the rest are summarised: a bad value repeats in every scenario.
constexpr std::size_t kMaxErrorLines = 20;

std::string located(const io::SweepSpec& spec, io::SpecMark mark) {
  return mark.line > 0 ? fmt::format("{}:{}:{}", spec.file, mark.line, mark.column) : spec.file;
}

std::vector<SweepSource> read_sources(const io::SweepSpec& spec, std::vector<std::string>& errors) {
  std::vector<SweepSource> sources;
  for (const io::SweepScenarioEntry& entry : spec.scenarios) {
    try {
      if (entry.path == "embedded") {
        for (const EmbeddedFile& f : embedded_scenarios())
          sources.push_back({"embedded:" + std::string(f.name), std::string(f.text)});
        continue;
      }
      if (entry.path.rfind("embedded:", 0) == 0) {
        bool found = false;
        for (const EmbeddedFile& f : embedded_scenarios()) {
          if ("embedded:" + std::string(f.name) != entry.path) continue;
          sources.push_back({entry.path, std::string(f.text)});
          found = true;
        }
        if (!found) throw InputError("no such embedded scenario '" + entry.path + "'");
        continue;
      }
      for (const std::filesystem::path& file : scenario_files(entry.path))
        sources.push_back({file.string(), io::read_scenario_text(file)});
    } catch (const InputError& e) {
      errors.push_back(located(spec, entry.mark) + ": key 'scenarios': " + e.what());
    }
  }
  std::set<std::string> seen;
  for (const SweepSource& s : sources) {
    if (!seen.insert(s.origin).second) {
      errors.push_back(located(spec, spec.scenarios_mark) + ": key 'scenarios': " + s.origin +
                       " is named twice");
    }
  }
  return sources;
}

// The overrides of a parameter set; each origin names its value in the spec so that an error in
// a scenario can be put back where the value was written.
std::vector<io::SetOverride> overrides_of(const io::SweepSpec& spec,
                                          const std::vector<std::string>& set) {
  std::vector<io::SetOverride> out;
  for (std::size_t j = 0; j < set.size(); ++j) {
    out.push_back(
        {spec.parameters[j].path, set[j], "vary." + spec.parameters[j].path + "=" + set[j]});
  }
  return out;
}

// An error of loading a cell, located at the spec's value when a value caused it.
std::string cell_error(const io::SweepSpec& spec, const SweepSource& source,
                       const std::vector<io::SetOverride>& overrides, const InputError& e) {
  std::string what = e.what();
  for (std::size_t j = 0; j < overrides.size(); ++j) {
    if (what.find(overrides[j].origin) == std::string::npos) continue;
    const io::SweepParameter& p = spec.parameters[j];
    io::SpecMark mark = p.mark;
    for (const io::SweepValue& v : p.values) {
      if (v.text == overrides[j].value) mark = v.mark;
    }
    const auto* located_error = dynamic_cast<const ScenarioError*>(&e);
    const std::string why = located_error ? located_error->message() : what;
    return located(spec, mark) + ": key 'vary." + p.path + "': " + overrides[j].value + " in " +
           source.origin + ": " + why;
  }
  return what;
}

// A varied key that a scenario overrides with a more specific one (a target's own radius_m
// hides safety_radius_m) runs the same scenario under different labels, and the study would
// report that the key does not matter. Such a key is an error: among the sets of a source that
// differ only in that key, no two may load to the same scenario everywhere. Sets drawn with
// sample: rarely share the other values, so they are judged only where they do.
void refuse_keys_without_effect(const SweepPlan& plan, std::vector<std::string>& errors,
                                std::size_t& more) {
  const io::SweepSpec& spec = plan.spec;
  for (std::size_t source = 0; source < plan.sources.size(); ++source) {
    std::vector<std::string> texts;
    for (const SweepCell& cell : plan.cells) {
      if (cell.source == source) texts.push_back(io::scenario_yaml(cell.scenario));
    }
    for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
      // Per combination of the other keys' values: the value of key j → the scenario's text.
      std::map<std::vector<std::string>, std::map<std::string, const std::string*>> groups;
      for (std::size_t set = 0; set < plan.sets.size(); ++set) {
        std::vector<std::string> others = plan.sets[set];
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(j));
        groups[others].emplace(plan.sets[set][j], &texts[set]);
      }
      bool compared = false, differs = false;
      for (const auto& [others, by_value] : groups) {
        if (by_value.size() < 2) continue;
        compared = true;
        for (const auto& [value, text] : by_value)
          differs = differs || *text != *by_value.begin()->second;
      }
      if (compared && !differs && errors.size() >= kMaxErrorLines) {
        ++more;
      } else if (compared && !differs) {
        errors.push_back(located(spec, spec.parameters[j].mark) + ": key 'vary." +
                         spec.parameters[j].path + "': every value gives the same scenario in " +
                         plan.sources[source].origin +
                         " (the scenario sets a more specific key that overrides it)");
      }
    }
  }
}

}  // namespace

Scenario SweepPlan::scenario_of(std::size_t run) const {
  Scenario s = cells[cell_of(run)].scenario;
  s.seed = seed_of(run);
  return s;
}

std::string shell_quoted(const std::string& text) {
  const bool plain = !text.empty() && text.find_first_not_of(
                                          "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789_-./:=,+@%") == std::string::npos;
  if (plain) return text;
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string SweepPlan::command_of(std::size_t run) const {
  const SweepCell& cell = cells[cell_of(run)];
  std::string command = "vochart report " + shell_quoted(sources[cell.source].origin) + " --seed " +
                        std::to_string(seed_of(run));
  for (const io::SetOverride& o : cell.overrides) command += " --set " + shell_quoted(o.text());
  return command;
}

SweepPlan plan_sweep(io::SweepSpec spec) {
  SweepPlan plan;
  std::vector<std::string> errors;
  plan.sources = read_sources(spec, errors);
  plan.sets = io::parameter_sets(spec);
  const double cells =
      static_cast<double>(plan.sources.size()) * static_cast<double>(plan.sets.size());
  if (cells > static_cast<double>(io::kMaxSweepCells)) {
    errors.push_back(
        fmt::format("{}: {} scenarios × {} parameter sets make {:.0f} cells; the limit is {}",
                    spec.file, plan.sources.size(), plan.sets.size(), cells, io::kMaxSweepCells));
  }
  std::set<std::string> seen;
  std::size_t more = 0;
  for (std::size_t source = 0; errors.empty() && source < plan.sources.size(); ++source) {
    for (std::size_t set = 0; set < plan.sets.size(); ++set) {
      SweepCell cell{source, set, {}, overrides_of(spec, plan.sets[set])};
      try {
        cell.scenario = io::load_scenario_text(plan.sources[source].text,
                                               plan.sources[source].origin, cell.overrides);
        plan.cells.push_back(std::move(cell));
      } catch (const InputError& e) {
        const std::string line = cell_error(spec, plan.sources[source], cell.overrides, e);
        if (!seen.insert(line).second) continue;
        if (errors.size() < kMaxErrorLines) {
          errors.push_back(line);
        } else {
          ++more;
        }
      }
    }
  }
  plan.spec = std::move(spec);
  if (errors.empty()) refuse_keys_without_effect(plan, errors, more);
  if (!errors.empty()) {
    if (more > 0) errors.push_back(fmt::format("… and {} more errors", more));
    const std::size_t n = errors.size();
    throw InputErrors(std::move(errors),
                      fmt::format("{}: {} error{} in the sweep; nothing was run or written",
                                  plan.spec.file, n, n > 1 ? "s" : ""));
  }
  return plan;
}

}  // namespace vochart::pipeline
