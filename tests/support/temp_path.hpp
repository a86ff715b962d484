#pragma once
// Temporary paths private to the test process, so test runs of several builds (or suites run in
// parallel by ctest) never share a file. They all live in one folder per process, removed when
// the process exits; VOCHART_KEEP_TEST_FILES=1 keeps it for a look after a failure.

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace vochart::test {

/// temp/vochart-test-<pid>: made on first use, removed with everything in it at exit.
inline const std::filesystem::path& process_temp_folder() {
  struct Folder {
    pid_t owner = ::getpid();
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("vochart-test-" + std::to_string(owner));
    Folder() { std::filesystem::create_directories(path); }
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
      // A forked child that exits normally must not take its parent's folder with it.
      if (::getpid() != owner || std::getenv("VOCHART_KEEP_TEST_FILES") != nullptr) return;
      std::error_code ec;  // a folder left behind must not fail the run at exit
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Folder folder;
  return folder.path;
}

/// temp/vochart-test-<pid>/<name>: nothing is created but the process folder.
inline std::filesystem::path temp_path(const std::string& name) {
  return process_temp_folder() / name;
}

}  // namespace vochart::test
