#pragma once
// Running the real vochart binary from tests: exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace vochart::test {

struct Run {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// Runs `vochart <args>` in `cwd`.
inline Run run_vochart(const std::string& args, const std::filesystem::path& cwd) {
  const auto out = cwd / ".stdout", err = cwd / ".stderr";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + VOCHART_BINARY + "' " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// An empty folder of that name under the temporary folder.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("vochart-test-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A head-on encounter that the own ship sees too late (action range 400 m): it enters TS1's circle.
inline const char* kCollidingScenario = R"(name: collide
duration_s: 300
avoidance: {action_range_m: 400}
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 3000, y_m: 0, course_deg: 180, speed_mps: 6}
)";

inline std::string scenario_path(const std::string& name) {
  return std::string(VOCHART_SOURCE_DIR) + "/scenarios/" + name;
}

}  // namespace vochart::test
