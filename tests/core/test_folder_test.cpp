// The test suite's own temporary folder: one per process, and only the process that made it
// removes it (a forked child that exits normally leaves its parent's folder alone).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "support/temp_path.hpp"

TEST_CASE("a forked child's exit leaves the test process's temporary folder", "[support]") {
  const std::filesystem::path& folder = vochart::test::process_temp_folder();
  REQUIRE(std::filesystem::is_directory(folder));
  const pid_t child = ::fork();
  if (child == 0) std::exit(0);  // runs the static destructors, as a child returning would
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK(WIFEXITED(status));
  CHECK(std::filesystem::is_directory(folder));
}
