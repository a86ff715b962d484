// The scenarios a command runs: every file once, in the order first named, however often and
// however it is named; distinct files keep distinct output folders.
#include "vochart/pipeline/inputs.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/files.hpp"

using namespace vochart;
namespace fs = std::filesystem;

namespace {

void write_scenario(const fs::path& file, const std::string& name) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << "name: " << name
                      << "\nduration_s: 60\nown_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: "
                         "6}\ntargets:\n  - {name: TS1, x_m: 3000, y_m: 0, course_deg: 180, "
                         "speed_mps: 5}\n";
}

std::vector<std::string> names_of(const std::vector<pipeline::ScenarioInput>& inputs) {
  std::vector<std::string> names;
  for (const pipeline::ScenarioInput& in : inputs) names.push_back(in.scenario.name);
  return names;
}

std::vector<std::string> folders_of(const std::vector<pipeline::ScenarioInput>& inputs) {
  std::vector<std::string> folders;
  for (const pipeline::ScenarioInput& in : inputs) folders.push_back(in.folder);
  return folders;
}

}  // namespace

TEST_CASE("a scenario file named twice runs once, where it was first named", "[pipeline][inputs]") {
  const fs::path dir = test::fresh_dir("inputs-once");
  write_scenario(dir / "set/a.yaml", "a");
  write_scenario(dir / "set/sub/b.yaml", "b");
  write_scenario(dir / "set/sub/c.yaml", "c");
  fs::create_symlink(dir / "set/sub/b.yaml", dir / "set/link-to-b.yaml");
  const std::string set = (dir / "set").string();
  // b by itself first; then the folder (a, the link to b, b, c); then the subfolder and c by a
  // roundabout relative path: nothing new.
  const fs::path relative_c =
      fs::relative(dir / "set/sub", fs::current_path()) / ".." / "sub" / "c.yaml";
  const auto inputs = pipeline::load_inputs(
      {(dir / "set/sub/b.yaml").string(), set, set + "/sub", relative_c.string()});
  CHECK(names_of(inputs) == std::vector<std::string>{"b", "a", "c"});
  CHECK(folders_of(inputs) == std::vector<std::string>{"b", "a", "c"});
  fs::remove_all(dir);
}

TEST_CASE("distinct files of one scenario name keep distinct folders", "[pipeline][inputs]") {
  const fs::path dir = test::fresh_dir("inputs-distinct");
  write_scenario(dir / "one/x.yaml", "x");
  write_scenario(dir / "two/x.yaml", "x");
  const auto inputs =
      pipeline::load_inputs({(dir / "one/x.yaml").string(), (dir / "two/x.yaml").string()});
  CHECK(folders_of(inputs) == std::vector<std::string>{"x", "x-2"});
  fs::remove_all(dir);
}

TEST_CASE("an embedded scenario named twice runs once", "[pipeline][inputs]") {
  const auto inputs =
      pipeline::load_inputs({"embedded:tian2015-scenario1.yaml", "embedded:imazu-01.yaml",
                             "embedded:tian2015-scenario1.yaml"});
  CHECK(names_of(inputs) == std::vector<std::string>{"tian2015-scenario1", "imazu-01"});
}
