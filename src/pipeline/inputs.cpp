#include "vochart/pipeline/inputs.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "embedded.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/output_names.hpp"
#include "vochart/io/scenario_loader.hpp"
#include "vochart/io/sweep_spec.hpp"

namespace vochart::pipeline {

namespace fs = std::filesystem;

std::vector<fs::path> scenario_files(const std::string& argument) {
  const fs::path path(argument);
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return {path};
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(path, ec)) {
    const auto ext = entry.path().extension();
    if (entry.is_regular_file() && (ext == ".yaml" || ext == ".yml") &&
        !io::is_sweep_spec_name(entry.path()))
      files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw InputError(argument + ": no *.yaml scenario files in this folder");
  return files;
}

namespace {

constexpr std::string_view kEmbeddedPrefix = "embedded:";

// The embedded scenario `embedded:<file name>` names; InputError listing them otherwise.
ScenarioInput load_embedded_one(const std::string& argument, const Overrides& overrides) {
  const std::string_view name = std::string_view(argument).substr(kEmbeddedPrefix.size());
  std::string known;
  for (const EmbeddedFile& f : embedded_scenarios()) {
    if (f.name == name) return {argument, io::load_scenario_text(f.text, argument, overrides), ""};
    known += (known.empty() ? "" : ", ") + std::string(f.name);
  }
  throw InputError(argument + ": no such embedded scenario (embedded: " + known + ")");
}

// Output folders unique among the inputs (names that sanitise alike get -2, -3, …).
void assign_folders(std::vector<ScenarioInput>& loaded) {
  std::vector<std::string> names;
  names.reserve(loaded.size());
  for (const ScenarioInput& l : loaded) names.push_back(l.scenario.name);
  const std::vector<std::string> folders = io::unique_folder_names(names);
  for (std::size_t i = 0; i < loaded.size(); ++i) loaded[i].folder = folders[i];
}

// What makes two arguments the same scenario: the file itself, however it is spelt (relative,
// with "..", through a link), or the embedded name.
std::string identity_of(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  if (ec) return file.lexically_normal().string();
  const fs::path canonical = fs::weakly_canonical(absolute, ec);
  return ec ? absolute.lexically_normal().string() : canonical.string();
}

}  // namespace

std::vector<ScenarioInput> load_inputs(const std::vector<std::string>& arguments,
                                       const Overrides& overrides) {
  std::vector<ScenarioInput> loaded;
  std::vector<std::string> errors;
  // A file named twice (by itself and in its folder, or by two spellings) runs once, where it
  // was first named: a second run would give the same result into a folder of its own.
  std::set<std::string> seen;
  for (const std::string& argument : arguments) {
    try {
      if (argument.rfind(kEmbeddedPrefix, 0) == 0) {
        if (seen.insert(argument).second) loaded.push_back(load_embedded_one(argument, overrides));
        continue;
      }
      for (const fs::path& file : scenario_files(argument)) {
        if (!seen.insert(identity_of(file)).second) continue;
        try {
          loaded.push_back({file.string(), io::load_scenario_file(file, overrides), ""});
        } catch (const InputError& e) {
          errors.emplace_back(e.what());
        }
      }
    } catch (const InputError& e) {
      errors.emplace_back(e.what());
    }
  }
  if (!errors.empty()) {
    const std::size_t n = errors.size();
    throw InputErrors(std::move(errors), std::to_string(n) + " scenario input" +
                                             (n > 1 ? "s" : "") +
                                             " failed to load; nothing was written");
  }
  assign_folders(loaded);
  return loaded;
}

std::vector<ScenarioInput> load_embedded(const Overrides& overrides) {
  std::vector<ScenarioInput> loaded;
  for (const EmbeddedFile& f : embedded_scenarios()) {
    const std::string origin = "embedded:" + std::string(f.name);
    loaded.push_back({origin, io::load_scenario_text(f.text, origin, overrides), ""});
  }
  assign_folders(loaded);
  return loaded;
}

}  // namespace vochart::pipeline
