// Replays the fuzz corpus and every input that once crashed the fuzz target through the same
// code, in the ordinary test builds (dev, and ASan + UBSan in CI).
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "fuzz/fuzz_one_input.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files_in(const std::string& folder) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(vochart::test::source_dir()) / folder)) {
    if (e.is_regular_file()) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST_CASE("every input that once crashed, hung or exhausted vochart is handled",
          "[fuzz][regression]") {
  // The extreme inputs that hung, ran out of memory, hit undefined behaviour or escaped as an
  // internal error before loading bounded them, and every crash the fuzz target finds.
  const auto files = files_in("tests/fuzz/regressions");
  REQUIRE(files.size() >= 12);
  for (const fs::path& f : files) {
    INFO(f.filename().string());
    CHECK_NOTHROW(vochart::fuzz::fuzz_one_input(bytes_of(f)));
  }
}

TEST_CASE("the fuzz seed corpus loads or is refused cleanly", "[fuzz]") {
  const auto files = files_in("tests/fuzz/corpus");
  REQUIRE(files.size() >= 40);
  std::size_t loaded = 0;
  for (const fs::path& f : files) {
    INFO(f.filename().string());
    CHECK_NOTHROW(vochart::fuzz::fuzz_one_input(bytes_of(f)));
    try {
      vochart::io::load_scenario_text(bytes_of(f), f.string());
      ++loaded;
    } catch (const vochart::InputError&) {
    }
  }
  CHECK(loaded >= 24);           // the shipped scenarios
  CHECK(loaded < files.size());  // and malformed ones
}
