#pragma once
// Running the real vochart binary from tests: exit code, stdout and stderr.

#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "support/files.hpp"
#include "support/paths.hpp"

namespace vochart::test {

struct Run {
  int exit_code;
  std::string out;
  std::string err;
};

/// Runs `vochart <args>` in `cwd`.
inline Run run_vochart(const std::string& args, const std::filesystem::path& cwd) {
  const auto out = cwd / ".stdout", err = cwd / ".stderr";
  const std::string cmd = "cd '" + cwd.string() + "' && '" + vochart::test::binary() + "' " + args +
                          " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Run r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

/// A head-on encounter that the own ship sees too late (action range 400 m): it enters TS1's
/// circle.
inline const char* kCollidingScenario = R"(name: collide
duration_s: 300
avoidance: {action_range_m: 400}
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 3000, y_m: 0, course_deg: 180, speed_mps: 6}
)";

/// The "decoded/total" counts of the data-images attribute a page's self-check sets; {-1, -1}
/// when absent. (No std::regex: GCC 12 warns inside it under the sanitizers.)
inline std::pair<int, int> images_decoded(const std::string& dom) {
  const std::string key = "data-images=\"";
  const auto at = dom.find(key);
  int decoded = -1, total = -1;
  if (at != std::string::npos &&
      std::sscanf(dom.c_str() + at + key.size(), "%d/%d", &decoded, &total) != 2) {
    decoded = total = -1;
  }
  return {decoded, total};
}

/// The whole number written just before `suffix` in `text`, or -1.
inline long number_before(const std::string& text, const std::string& suffix) {
  const auto at = text.find(suffix);
  if (at == std::string::npos) return -1;
  std::size_t start = at;
  while (start > 0 && std::isdigit(static_cast<unsigned char>(text[start - 1]))) --start;
  return start == at ? -1 : std::stol(text.substr(start, at - start));
}

inline std::string scenario_path(const std::string& name) {
  return std::string(vochart::test::source_dir()) + "/scenarios/" + name;
}

}  // namespace vochart::test
