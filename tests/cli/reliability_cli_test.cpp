// The command line at its edges: every bad file located on its own line, documented exit codes,
// no write through links, colliding names, concurrent runs and what killed runs left.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/cli_run.hpp"
#include "support/paths.hpp"
#include "vochart/core/sanitizers.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using namespace vochart::test;

namespace {

const char* kShort = R"(name: NAME
duration_s: 30
own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 6}
targets:
  - {name: TS1, x_m: 3000, y_m: 300, course_deg: 180, speed_mps: 6}
)";

std::string named(const std::string& name, const std::string& body = kShort) {
  std::string s = body;
  return s.replace(s.find("NAME"), 4, "\"" + name + "\"");
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("validate checks every file and gives each error one located line", "[cli][errors]") {
  const fs::path dir = fresh_dir("every-file");
  std::ofstream(dir / "a-complex.yaml") << "? [a, b]: 1\nname: x\n";
  std::ofstream(dir / "b-utf8.yaml", std::ios::binary) << named("T\xff");
  std::string radius = named("r");
  radius.replace(radius.rfind("speed_mps: 6}\n"), 14, "speed_mps: 6, radius_m: 1e308}\n");
  std::ofstream(dir / "c-radius.yaml") << radius;
  std::ofstream(dir / "d-good.yaml") << named("good");
  std::ofstream(dir / "e-escape.yaml") << named("\\e[31mred\\nvochart: ok");
  const Run r = run_vochart(
      "validate a-complex.yaml b-utf8.yaml c-radius.yaml d-good.yaml "
      "e-escape.yaml",
      dir);
  CHECK(r.exit_code == 2);  // an input error, not "internal error" (3)
  const auto err = lines_of(r.err);
  REQUIRE(err.size() == 5);  // four errors, then the count
  CHECK_THAT(err[0], Contains("a-complex.yaml:1:3") && Contains("[a, b]"));
  CHECK_THAT(err[1], Contains("b-utf8.yaml:1:7") && Contains("key 'name'") && Contains("0xFF"));
  CHECK_THAT(err[2], Contains("c-radius.yaml:5:") && Contains("targets[0].radius_m") &&
                         Contains("kMaxRadiusM"));
  CHECK_THAT(err[3], Contains("e-escape.yaml:1:7") && Contains("\\x1B[31mred\\nvochart: ok"));
  CHECK_THAT(err[4], Contains("4 scenario inputs failed"));
  CHECK(r.err.find('\x1b') == std::string::npos);
  CHECK(r.out.empty());  // nothing is reported ok while any input is bad
}

TEST_CASE("help documents the exit codes", "[cli]") {
  const Run help = run_vochart("--help", fresh_dir("help"));
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Contains("Exit codes: 0") && Contains("1 an outcome check failed") &&
                           Contains("2 usage or input error") && Contains("3 internal error"));
}

TEST_CASE("a scenario that is a FIFO or a device is refused at once", "[cli][errors]") {
  const fs::path dir = fresh_dir("fifo");
  REQUIRE(::mkfifo((dir / "pipe.yaml").c_str(), 0600) == 0);
  const Run r = run_vochart("validate pipe.yaml /dev/zero", dir);  // would block or never end
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Contains("pipe.yaml: is a FIFO") && Contains("/dev/zero: is a device"));
}

TEST_CASE("simulate refuses a symbolic link planted at the scenario's folder", "[cli][links]") {
  const fs::path dir = fresh_dir("link");
  std::ofstream(dir / "s.yaml") << named("victim");
  fs::create_directories(dir / "elsewhere");
  std::ofstream(dir / "elsewhere/keep.txt") << "precious";
  fs::create_directories(dir / "out");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out/victim");
  for (const char* command : {"simulate", "render --format svg", "report --no-replay"}) {
    INFO(command);
    const Run r = run_vochart(std::string(command) + " s.yaml -o out", dir);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Contains("out/victim") && Contains("symbolic link"));
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir / "elsewhere")) ++files;
    CHECK(files == 1);
  }
}

TEST_CASE("a batch that stops part way leaves no index of an earlier batch", "[cli][batch]") {
  const fs::path dir = fresh_dir("stopped-batch");
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in/a.yaml") << named("alpha");
  std::ofstream(dir / "in/b.yaml") << named("beta");
  REQUIRE(run_vochart("batch in -o out -j 1", dir).exit_code == 0);
  REQUIRE(fs::is_regular_file(dir / "out/index.html"));
  // The second scenario's folder cannot be written (a link is planted there): the batch fails.
  fs::remove_all(dir / "out/beta");
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "out/beta");
  const Run r = run_vochart("batch in -o out -j 1", dir);
  CHECK(r.exit_code == 2);
  for (const char* file : {"index.html", "summary.json", "junit.xml"}) {
    INFO(file);
    CHECK_FALSE(fs::exists(dir / "out" / file));
  }
  CHECK(fs::is_empty(dir / "elsewhere"));
}

TEST_CASE("a batch gives reserved and colliding scenario names their own folders",
          "[cli][names][batch]") {
  const fs::path dir = fresh_dir("reserved");
  fs::create_directories(dir / "in");
  int k = 0;
  for (const char* name : {"index.html", "junit.xml", "summary.json", "TS 1", "TS_1"})
    std::ofstream(dir / "in" / (std::to_string(k++) + ".yaml")) << named(name);
  const Run r = run_vochart("batch in -o out -j 2", dir);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::is_regular_file(dir / "out/index.html"));
  CHECK(fs::is_regular_file(dir / "out/junit.xml"));
  CHECK(fs::is_regular_file(dir / "out/summary.json"));
  for (const char* folder : {"index.html-2", "junit.xml-2", "summary.json-2", "TS_1", "TS_1-2"})
    CHECK(fs::is_regular_file(dir / "out" / folder / "index.html"));
  const auto summary = nlohmann::json::parse(slurp(dir / "out/summary.json"));
  CHECK(summary["scenarios"][3]["folder"] == "TS_1");
  CHECK(summary["scenarios"][4]["folder"] == "TS_1-2");
  CHECK(std::system(("xmllint --noout '" + (dir / "out/junit.xml").string() + "'").c_str()) == 0);
  // Deterministic: a second identical batch writes the same junit.xml and summary.json.
  const std::string junit = slurp(dir / "out/junit.xml"), json = slurp(dir / "out/summary.json");
  REQUIRE(run_vochart("batch in -o out -j 2", dir).exit_code == 0);
  CHECK(slurp(dir / "out/junit.xml") == junit);
  CHECK(slurp(dir / "out/summary.json") == json);
  REQUIRE(run_vochart("batch in -o timed -j 2 --junit-times", dir).exit_code == 0);
  CHECK_THAT(slurp(dir / "timed/junit.xml"), Contains("time=\""));
}

TEST_CASE("two runs into one output folder at once both finish, one after the other",
          "[cli][lock]") {
  const fs::path dir = fresh_dir("concurrent");
  std::ofstream(dir / "a.yaml") << named("a");
  const std::string one = "'" + std::string(vochart::test::binary()) + "' simulate a.yaml -o out";
  const std::string cmd = "cd '" + dir.string() + "' && (" + one + " >o1 2>e1 & " + one +
                          " >o2 2>e2 & wait) && cat e1 e2";
  CHECK(std::system(cmd.c_str()) == 0);
  CHECK(fs::is_regular_file(dir / "out/a/summary.json"));
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    CHECK(e.path().filename().string().front() != '.');  // no temporaries left
}

TEST_CASE("the next run removes what a killed run left in the output folder", "[cli][stale]") {
  const fs::path dir = fresh_dir("stale");
  std::ofstream(dir / "a.yaml") << named("a");
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);  // a pid that is gone
  const std::string dead = std::to_string(child);
  fs::create_directories(dir / "out" / (".a.staging-" + dead + "-x1y2z3") / "frames");
  fs::create_directories(dir / "out" / (".old-report.partial-" + dead + "-0"));
  fs::create_directories(dir / "out/a");
  std::ofstream(dir / "out/a" / (".trajectory.csv.tmp-" + dead + "-abcdefabcdef")) << "half";
  REQUIRE(run_vochart("simulate a.yaml -o out", dir).exit_code == 0);
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    left.push_back(e.path().lexically_relative(dir / "out").string());
  std::sort(left.begin(), left.end());
  CHECK(left ==
        std::vector<std::string>{"a", "a/events.json", "a/summary.json", "a/trajectory.csv"});
}

TEST_CASE("a run that needs more memory than the machine gives says so and exits 2",
          "[cli][errors]") {
  if (vochart::kSanitizerMalloc) {
    WARN("a sanitizer reserves more address space than the limit this test sets");
    return;
  }
  const fs::path dir = fresh_dir("oom");
  // Ten targets for 30 000 s: about 700 MB of recorded instants, over a 600 MB address space.
  std::string text =
      "name: big\nduration_s: 30000\n"
      "own_ship: {x_m: 0, y_m: 0, course_deg: 0, speed_mps: 5}\ntargets:\n";
  for (int i = 0; i < 10; ++i) {
    text += "  - {name: T" + std::to_string(i) + ", x_m: " + std::to_string(-9000 + 2000 * i) +
            ", y_m: 15000, course_deg: 180, speed_mps: 4}\n";
  }
  std::ofstream(dir / "big.yaml") << text;
  const std::string cmd = "cd '" + dir.string() + "' && (ulimit -v 600000; '" + binary() +
                          "' simulate big.yaml -o out) > out.txt 2> err.txt";
  const int status = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 2);
  const std::string err = slurp(dir / "err.txt");
  CHECK_THAT(err, Contains("vochart: error: out of memory") && Contains("duration_s"));
  CHECK_FALSE(fs::exists(dir / "out/big/trajectory.csv"));
  fs::remove_all(dir);
}
