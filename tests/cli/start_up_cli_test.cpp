// vochart starts itself once more with glibc's huge-page heaps asked for (src/cli/main.cpp),
// keeping the tunables a user set and a choice of theirs about this one; and it keeps llvmpipe's
// rasterizer on the calling thread unless the user set LP_NUM_THREADS.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>

#include "support/cli_run.hpp"
#include "vochart/core/sanitizers.hpp"
#include "vochart/io/safe_write.hpp"

using namespace vochart;
using namespace vochart::test;
namespace fs = std::filesystem;

namespace {

// GLIBC_TUNABLES in the environment the process `pid` runs with now, if set.
std::optional<std::string> tunables_of(pid_t pid) {
  const std::string all = slurp("/proc/" + std::to_string(pid) + "/environ");
  const std::string key = "GLIBC_TUNABLES=";
  for (std::size_t at = 0; at < all.size(); at = all.find('\0', at) + 1) {
    if (all.compare(at, key.size(), key) == 0) {
      return all.substr(at + key.size(), all.find('\0', at) - at - key.size());
    }
    if (all.find('\0', at) == std::string::npos) break;
  }
  return std::nullopt;
}

// Starts `vochart report` into `out` while this process holds the folder's lock, waits until
// it says it waits, and returns its GLIBC_TUNABLES then (the restart, if any, is done by then).
std::optional<std::string> tunables_while_waiting(const fs::path& dir, const char* tunables,
                                                  const char* preload = nullptr) {
  static int run = 0;
  const fs::path err_file = dir / ("err-" + std::to_string(++run) + ".txt");
  const io::OutputLock lock(dir / "out");
  const pid_t child = ::fork();
  if (child == 0) {
    if (tunables != nullptr) {
      ::setenv("GLIBC_TUNABLES", tunables, 1);
    } else {
      ::unsetenv("GLIBC_TUNABLES");
    }
    if (preload != nullptr) ::setenv("LD_PRELOAD", preload, 1);
    const int err = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_RDWR);
    ::dup2(err, 2);
    ::dup2(null, 1);
    const std::string scenario = std::string(source_dir()) + "/scenarios/tian2015-scenario1.yaml";
    const std::string out = (dir / "out").string();
    ::execl(binary(), "vochart", "report", scenario.c_str(), "--no-replay", "-o", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::optional<std::string> seen;
  bool waiting = false;
  for (int i = 0; i < 400 && !waiting; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    waiting = slurp(err_file).find("waiting for another vochart run") != std::string::npos;
  }
  CHECK(waiting);
  if (waiting) seen = tunables_of(child);
  return seen;  // the lock goes, the report runs
}

}  // namespace

TEST_CASE("vochart restarts once with huge-page heaps and keeps the user's tunables",
          "[cli][start-up]") {
  if (kSanitizerMalloc) {
    WARN("a sanitizer's malloc is not glibc's: vochart does not restart");
    return;
  }
  const fs::path dir = fresh_dir("restart");
  CHECK(tunables_while_waiting(dir, nullptr) == "glibc.malloc.hugetlb=1");
  // The added tunable goes first. glibc 2.36 ends the string it parsed after the first tunable
  // in place (the process's own copy keeps all), so /proc may show only a prefix of it.
  const std::string full = "glibc.malloc.hugetlb=1:glibc.malloc.tcache_count=7";
  const std::optional<std::string> shown =
      tunables_while_waiting(dir, "glibc.malloc.tcache_count=7");
  REQUIRE(shown.has_value());
  CHECK((*shown == full || full.rfind(*shown + ":", 0) == 0));
  // A choice about this tunable is the user's: no restart.
  CHECK(tunables_while_waiting(dir, "glibc.malloc.hugetlb=0") == "glibc.malloc.hugetlb=0");
  // Under valgrind (its preload named; the loader skips a missing file) the run stays put.
  CHECK_FALSE(tunables_while_waiting(dir, nullptr, "/nonexistent/vgpreload_core-amd64-linux.so"));
  int status = 0;
  while (::wait(&status) > 0) CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  CHECK(fs::is_regular_file(dir / "out/tian2015-scenario1/index.html"));
  fs::remove_all(dir);
}

TEST_CASE("vochart started through the dynamic loader runs, without a restart", "[cli][start-up]") {
  // /proc/self/exe is the loader then: a restart through it would run "--version" as a program.
  const char* loader = "/lib64/ld-linux-x86-64.so.2";
  if (!fs::exists(loader)) {
    WARN("no " << loader << " here");
    return;
  }
  const fs::path dir = fresh_dir("loader");
  const std::string cmd = std::string(loader) + " '" + binary() + "' --version >'" +
                          (dir / "out.txt").string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  CHECK((WIFEXITED(status) && WEXITSTATUS(status) == 0));
  CHECK(slurp(dir / "out.txt").rfind("vochart ", 0) == 0);
  fs::remove_all(dir);
}

namespace {

// LP_NUM_THREADS as the processes vochart starts see it: `vochart animate` runs a stand-in
// ffmpeg, first on PATH, that writes down its environment.
std::string lp_threads_seen_by_ffmpeg(const fs::path& dir, const char* user_value) {
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  const fs::path seen = dir / "seen.txt";
  fs::remove(seen);
  {
    std::ofstream script(bin / "ffmpeg");
    script << "#!/bin/sh\nprintf '%s' \"${LP_NUM_THREADS-unset}\" >'" << seen.string()
           << "'\ncat >/dev/null\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const std::string scenario = std::string(source_dir()) + "/scenarios/tian2015-scenario1.yaml";
  const std::string set = user_value ? std::string("LP_NUM_THREADS=") + user_value + " " : "";
  const std::string cmd = "cd '" + dir.string() + "' && unset LP_NUM_THREADS; " + set + "PATH='" +
                          bin.string() + "':\"$PATH\" '" + binary() + "' animate '" + scenario +
                          "' --every 300 --size 320x240 --format mp4 -o out >/dev/null 2>&1";
  (void)std::system(cmd.c_str());  // the stand-in writes no video: the run may fail after
  return slurp(seen);
}

}  // namespace

TEST_CASE("vochart keeps llvmpipe on the calling thread unless the user chose", "[cli][start-up]") {
  const fs::path dir = fresh_dir("llvmpipe-threads");
  CHECK(lp_threads_seen_by_ffmpeg(dir, nullptr) == "0");
  CHECK(lp_threads_seen_by_ffmpeg(dir, "3") == "3");
  fs::remove_all(dir);
}
