// What a scenario file may be: a regular file within the size limit, clean UTF-8 text, keys that
// are plain text. Every refusal is located and one printable line.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <future>

#include "io/loader_fixture.hpp"
#include "support/temp_path.hpp"
#include "vochart/core/errors.hpp"
#include "vochart/io/limits.hpp"
#include "vochart/io/scenario_loader.hpp"

using namespace vochart;
using namespace vochart::test;
using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return temp_path("text-" + name); }

void write(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

// A message is one line with nothing a terminal acts on.
bool printable_line(const std::string& s) {
  for (unsigned char c : s) {
    if (c < 0x20 || c == 0x7F) return false;
  }
  return s == one_line(s);
}

}  // namespace

TEST_CASE("a complex key is refused with its position and the key written out",
          "[io][text][errors]") {
  const ScenarioError e = error_of("? [a, b]: 1\nname: x\n");
  CHECK(e.line() == 1);
  CHECK(e.column() == 3);
  CHECK_THAT(e.key(), Contains("[a, b]"));
  CHECK_THAT(e.what(), Contains("bad.yaml:1:3") && Contains("plain text"));
  CHECK_THAT(error_of(valid_with("  x_m: 0\n", "  x_m: 0\n  ? {k: v}\n  : 1\n")).what(),
             Contains("bad.yaml:5:5") && Contains("own_ship.{k: v}"));
}

TEST_CASE("text that is not UTF-8 is refused at load with its key or position",
          "[io][text][errors]") {
  // In a value: the key path, the position and the byte.
  const ScenarioError value = error_of(valid_with("name: TS1", "name: \"T\xff\xfe\""));
  CHECK(value.key() == "targets[0].name");
  CHECK(value.line() == 9);
  CHECK_THAT(value.what(), Contains("0xFF") && Contains("UTF-8"));
  CHECK(printable_line(value.what()));
  // In a comment, where no key is: line and column of the byte.
  const ScenarioError comment = error_of(valid_with("seed: 3", "seed: 3 # caf\xe9"));
  CHECK(comment.line() == 2);
  CHECK(comment.column() == 14);
  CHECK_THAT(comment.what(), Contains("0xE9"));
  // Overlong forms and surrogates are not UTF-8 either.
  CHECK_THAT(error_of(valid_with("name: test",
                                 "name: \"a\xc0\xaf"
                                 "b\""))
                 .what(),
             Contains("0xC0"));
  CHECK_THAT(error_of(valid_with("name: test", "name: \"a\xed\xa0\x80\"")).what(),
             Contains("0xED"));
  // Real UTF-8 loads.
  CHECK(io::load_scenario_text(valid_with("name: TS1", "name: \"Ålesund 号\""), "ok.yaml")
            .targets[0]
            .name == "Ålesund 号");
}

TEST_CASE("control characters in names are refused and echoed escaped", "[io][text][errors]") {
  for (const char* name : {"\"a\\e[31mred\"", "\"two\\nlines\"", "\"tab\\tbed\"", "\"nul\\0\"",
                           "\"rtl\\u202Eevil\""}) {
    INFO(name);
    const ScenarioError e = error_of(valid_with("name: TS1", std::string("name: ") + name));
    CHECK(e.key() == "targets[0].name");
    CHECK_THAT(e.what(), Contains("name must be UTF-8 on one line"));
    CHECK(printable_line(e.what()));
  }
  // A description may hold line breaks; an escape character there is still refused.
  CHECK(
      io::load_scenario_text(valid_plus("description: |\n  two\n  lines"), "ok.yaml").description ==
      "two\nlines\n");
  CHECK(error_of(valid_plus("description: \"bell\\a\"")).key() == "description");
  // An unknown key that would forge a second error line comes out on one.
  const ScenarioError forged = error_of(valid_plus("\"x\\nvochart: ok\": 1"));
  CHECK_THAT(forged.what(), Contains("x\\nvochart: ok") && Contains("unknown key"));
  CHECK(printable_line(forged.what()));
}

TEST_CASE("empty names are refused", "[io][text][errors]") {
  CHECK(error_of(valid_with("name: TS1", "name: \"\"")).key() == "targets[0].name");
  CHECK(error_of(valid_with("name: test", "name: \"\"")).key() == "name");
}

TEST_CASE("a scenario path that is not a regular file is refused before reading",
          "[io][text][limits]") {
  CHECK_THROWS_WITH(io::load_scenario_file("/dev/zero"),
                    Contains("/dev/zero") && Contains("a device") && Contains("regular file"));
  CHECK_THROWS_WITH(io::load_scenario_file(fs::temp_directory_path()), Contains("a folder"));
  // A FIFO with no writer would block a reader for ever: refused at once. If the refusal ever
  // regresses, a writer is opened and closed so the test ends (and fails) instead of hanging.
  const fs::path fifo = scratch("pipe.yaml");
  fs::remove(fifo);
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto load = std::async(std::launch::async, [&] {
    try {
      io::load_scenario_file(fifo);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  });
  if (load.wait_for(std::chrono::seconds(5)) != std::future_status::ready) {
    ::close(::open(fifo.c_str(), O_WRONLY));
    FAIL("reading a FIFO blocked");
  }
  CHECK_THAT(load.get(), Contains("a FIFO"));
  fs::remove(fifo);
}

TEST_CASE("a scenario file larger than the limit is refused naming it", "[io][text][limits]") {
  const fs::path big = scratch("big.yaml");
  write(big, std::string(kValid) + "# " + std::string(io::kMaxScenarioFileBytes, 'x') + "\n");
  CHECK_THROWS_WITH(io::load_scenario_file(big),
                    Contains("big.yaml") && Contains("kMaxScenarioFileBytes"));
  // Exactly at the limit still loads.
  std::string at_limit = std::string(kValid) + "# ";
  at_limit += std::string(io::kMaxScenarioFileBytes - at_limit.size() - 1, 'x') + "\n";
  REQUIRE(at_limit.size() == io::kMaxScenarioFileBytes);
  write(big, at_limit);
  CHECK(io::load_scenario_file(big).name == "test");
  // A link to a regular file is followed (scenario folders often link shared files).
  const fs::path link = scratch("link.yaml");
  fs::remove(link);
  fs::create_symlink(big, link);
  CHECK(io::load_scenario_file(link).name == "test");
  fs::remove_all(big.parent_path());
}

TEST_CASE("the loader turns every yaml-cpp failure into a located scenario error",
          "[io][text][errors]") {
  // Inputs that once escaped as bare yaml-cpp exceptions or odd node types.
  for (const char* text : {"name: [unclosed\n", "- just\n- a list\n", "plain scalar\n",
                           "name: x\nown_ship: 5\n", "name: x\nown_ship: {model: [1, 2]}\n",
                           "name: x\ntargets: {a: 1}\n", "name: x\norigin: 3\n", "&a [*a]\n",
                           "name: !!binary AAAA\n", "name: x\nview: {width_m: [1]}\n"}) {
    INFO(text);
    CHECK_THROWS_AS(io::load_scenario_text(text, "bad.yaml"), ScenarioError);
  }
}

TEST_CASE("a file of two YAML documents is refused at the second, a trailing --- is not",
          "[io][text][errors]") {
  const std::string one = kValid;
  const ScenarioError e = error_of(one + "---\n" + one);
  const auto lines = static_cast<int>(std::count(one.begin(), one.end(), '\n'));
  CHECK(e.line() == lines + 2);
  CHECK_THAT(e.what(), Contains("a second YAML document"));
  CHECK_NOTHROW(io::load_scenario_text(one + "---\n", "ok.yaml"));
  CHECK_NOTHROW(io::load_scenario_text("---\n" + one, "ok.yaml"));
  CHECK_NOTHROW(io::load_scenario_text("# a comment\n---\n" + one + "...\n# the end\n", "ok.yaml"));
  // After an end marker, or on the marker's own line.
  CHECK(error_of(one + "...\nname: b\n").line() == lines + 2);
  CHECK(error_of(one + "--- {name: b}\n").line() == lines + 1);
  // A malformed file is read once: yaml-cpp's LoadAll looped for ever on it (a fuzzer's find,
  // tests/fuzz/regressions/loadall-loop.yaml).
  CHECK_THROWS_AS(io::load_scenario_text("a: 1\n, b)\n# c: d\n", "bad.yaml"), ScenarioError);
  // A first line yaml-cpp cannot begin a document with is a syntax error there, not an empty file.
  const ScenarioError comma = error_of("# a comment\n, TCPA 1800 s).\n" + one);
  CHECK(comma.line() == 2);
  CHECK_THAT(comma.what(), Contains("YAML syntax: no document could be read"));
  CHECK_THAT(error_of("null\n").what(), Contains("the file is empty"));
}
