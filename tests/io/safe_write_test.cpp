// The safe writes: whole files or nothing, no write through a planted link, unpredictable
// temporary names, interrupted writers cleaned up by the next run, one run per output folder.
#include "vochart/io/safe_write.hpp"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string_view>
#include <thread>
#include <vector>

#include "support/files.hpp"
#include "support/temp_path.hpp"
#include "vochart/core/errors.hpp"

using namespace vochart;
using vochart::test::fresh_dir;
using vochart::test::slurp;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

void put(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

// A pid that ran and is gone.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

// Runs `body` in a child that ends itself at fault step `step`; returns the child's exit code.
template <class F>
int run_until_step(const char* step, F body) {
  static const char* target_step;
  target_step = step;
  const pid_t pid = ::fork();
  if (pid == 0) {
    io::testing::set_fault_hook([](const char* at) {
      if (std::string(at) == target_step) ::_exit(42);  // a kill at that point
    });
    try {
      body();
    } catch (...) {
      ::_exit(1);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string recorded_temp;
void record_temp_name(const char* step) {
  if (std::string(step) != "file-written") return;
  for (const auto& e : fs::directory_iterator(vochart::test::temp_path("safe-names"))) {
    const std::string n = e.path().filename().string();
    if (n.rfind(".f.txt.tmp-", 0) == 0) recorded_temp = n;
  }
}

}  // namespace

TEST_CASE("a file is written whole and replaced whole, leaving no temporary file",
          "[io][safe-write]") {
  const fs::path dir = fresh_dir("whole");
  io::write_file_atomic(dir / "sub/a.txt", "first");
  CHECK(slurp(dir / "sub/a.txt") == "first");
  io::write_file_atomic(dir / "sub/a.txt", std::string(100000, 'x'));
  CHECK(slurp(dir / "sub/a.txt") == std::string(100000, 'x'));
  CHECK(names_in(dir / "sub") == std::set<std::string>{"a.txt"});
  // Mode as any new file: the umask applies (not mkstemp's 0600).
  struct stat st {};
  REQUIRE(::stat((dir / "sub/a.txt").c_str(), &st) == 0);
  const mode_t mask = ::umask(0);
  ::umask(mask);
  CHECK((st.st_mode & 0777) == (0666 & ~mask));
  fs::remove_all(dir);
}

TEST_CASE("a symbolic link at the destination is refused and what it points at is untouched",
          "[io][safe-write][links]") {
  const fs::path dir = fresh_dir("link");
  put(dir / "outside.txt", "precious");
  fs::create_symlink(dir / "outside.txt", dir / "out.csv");
  CHECK_THROWS_WITH(io::write_file_atomic(dir / "out.csv", "evil"),
                    Contains("out.csv") && Contains("symbolic link"));
  CHECK(slurp(dir / "outside.txt") == "precious");
  CHECK(fs::is_symlink(dir / "out.csv"));
  // A dangling link too (it would create the file it names).
  fs::create_symlink(dir / "created-by-link", dir / "dangling");
  CHECK_THROWS_WITH(io::write_file_atomic(dir / "dangling", "x"), Contains("symbolic link"));
  CHECK_FALSE(fs::exists(dir / "created-by-link"));
  // A link where a scenario folder goes, for writers that write into it directly.
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "scenario");
  CHECK_THROWS_WITH(io::output_folder(dir, "scenario"), Contains("symbolic link"));
  CHECK(io::output_folder(dir, "real") == dir / "real");
  CHECK(fs::is_directory(dir / "real"));
  put(dir / "file", "");
  CHECK_THROWS_WITH(io::output_folder(dir, "file"), Contains("not a folder"));
  fs::remove_all(dir);
}

TEST_CASE("temporary names are unpredictable, so links planted at the old names catch nothing",
          "[io][safe-write][links]") {
  const fs::path dir = vochart::test::temp_path("safe-names");
  fs::remove_all(dir);
  fs::create_directories(dir);
  put(dir / "outside.txt", "precious");
  // 0.1 wrote <file>.tmp-<pid>-<n>: plant links at every such name this process could use.
  for (int n = 0; n < 200; ++n) {
    fs::create_symlink(dir / "outside.txt",
                       dir / ("f.txt.tmp-" + std::to_string(::getpid()) + "-" + std::to_string(n)));
  }
  io::testing::set_fault_hook(record_temp_name);
  std::set<std::string> temps;
  for (int k = 0; k < 5; ++k) {
    io::write_file_atomic(dir / "f.txt", "content " + std::to_string(k));
    temps.insert(recorded_temp);
  }
  io::testing::set_fault_hook(nullptr);
  CHECK(slurp(dir / "outside.txt") == "precious");
  CHECK(slurp(dir / "f.txt") == "content 4");
  CHECK(temps.size() == 5);  // a fresh name every time
  for (const std::string& t : temps) {
    const std::string prefix = ".f.txt.tmp-" + std::to_string(::getpid()) + "-";
    CHECK_THAT(t, StartsWith(prefix));
    CHECK(t.size() == prefix.size() + 12);
  }
  fs::remove_all(dir);
}

TEST_CASE("errors name the system's reason, not the success of a later cleanup",
          "[io][safe-write][errors]") {
  const fs::path dir = fresh_dir("errno");
  fs::create_directories(dir / "index.html/inner");
  CHECK_THROWS_WITH(io::write_file_atomic(dir / "index.html", "page"), Contains("is a folder"));
  put(dir / "plain", "x");
  CHECK_THROWS_WITH(io::write_file_atomic(dir / "plain/child.txt", "x"),
                    Contains("plain") && !Contains("Success"));
  // A folder appearing at the destination while the file is written: rename's own error.
  static fs::path target;
  target = dir / "late.txt";
  io::testing::set_fault_hook([](const char* step) {
    if (std::string(step) == "file-written") fs::create_directories(target / "x");
  });
  try {
    io::write_file_atomic(target, "data");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK_THAT(e.what(),
               Contains("cannot replace") && Contains("directory") && !Contains("Success"));
  }
  io::testing::set_fault_hook(nullptr);
  CHECK(names_in(dir).count("late.txt") == 1);
  for (const std::string& n : names_in(dir)) CHECK(n.find(".tmp-") == std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("a writer killed before its rename leaves the old file, and the next run cleans up",
          "[io][safe-write][interrupt]") {
  const fs::path dir = fresh_dir("kill-file");
  io::write_file_atomic(dir / "summary.json", "old");
  CHECK(run_until_step("file-written",
                       [&] { io::write_file_atomic(dir / "summary.json", "new"); }) == 42);
  CHECK(slurp(dir / "summary.json") == "old");
  CHECK(names_in(dir).size() == 2);  // the file and the dead writer's temporary
  CHECK(io::remove_stale_outputs(dir) == 1);
  CHECK(names_in(dir) == std::set<std::string>{"summary.json"});
  fs::remove_all(dir);
}

TEST_CASE("a staged folder replaces the old one whole, or not at all", "[io][safe-write][staged]") {
  for (bool two_renames : {false, true}) {
    INFO("two renames " << two_renames);
    io::testing::force_two_renames(two_renames);
    const fs::path dir = fresh_dir("staged");
    {
      io::StagedFolder first(dir / "report");
      io::write_file_atomic(first.path() / "a.txt", "1");
      io::write_file_atomic(first.path() / "old-only.txt", "1");
      first.commit();
    }
    CHECK(slurp(dir / "report/a.txt") == "1");
    {
      io::StagedFolder abandoned(dir / "report");
      io::write_file_atomic(abandoned.path() / "a.txt", "never");
    }  // destroyed uncommitted
    CHECK(slurp(dir / "report/a.txt") == "1");
    {
      io::StagedFolder second(dir / "report");
      io::write_file_atomic(second.path() / "a.txt", "2");
      second.commit();
    }
    CHECK(slurp(dir / "report/a.txt") == "2");
    CHECK_FALSE(fs::exists(dir / "report/old-only.txt"));
    CHECK(names_in(dir) == std::set<std::string>{"report"});
    // The folder is as readable as any new folder (not mkdtemp's 0700).
    fs::create_directory(dir / "plain");
    CHECK(fs::status(dir / "report").permissions() == fs::status(dir / "plain").permissions());
    fs::remove_all(dir);
  }
  io::testing::force_two_renames(false);
}

namespace {

std::atomic<int> g_file_syncs{0}, g_folder_syncs{0};

void count_syncs(const char* step) {
  if (std::string_view(step) == "file-synced") ++g_file_syncs;
  if (std::string_view(step) == "folder-synced") ++g_folder_syncs;
}

}  // namespace

TEST_CASE("files of a staged folder are synced once, at the commit, other files each",
          "[io][safe-write][staged]") {
  const fs::path dir = fresh_dir("sync-once");
  g_file_syncs = 0;
  g_folder_syncs = 0;
  io::testing::set_fault_hook(count_syncs);
  {
    io::StagedFolder s(dir / "report");
    for (const char* name : {"a.txt", "b.txt", "frames/0001.png"})
      io::write_file_atomic(s.path() / name, name);
    CHECK(g_file_syncs == 0);
    io::write_file_atomic(dir / "index.html", "beside");  // not in the staging folder
    CHECK(g_file_syncs == 1);
    CHECK(g_folder_syncs == 0);
    s.commit();
    CHECK(g_folder_syncs == 1);
  }
  // Committed, the folder is an ordinary one again: a file written into it is synced itself.
  io::write_file_atomic(dir / "report/c.txt", "after");
  CHECK(g_file_syncs == 2);
  {
    io::StagedFolder abandoned(dir / "other");
    io::write_file_atomic(abandoned.path() / "a.txt", "never shown");
  }
  CHECK(g_folder_syncs == 1);  // a folder never committed is not synced
  io::testing::set_fault_hook(nullptr);
  CHECK(slurp(dir / "report/a.txt") == "a.txt");
  CHECK(slurp(dir / "report/frames/0001.png") == "frames/0001.png");
  fs::remove_all(dir);
}

TEST_CASE("a staged folder never replaces or writes through a symbolic link",
          "[io][safe-write][links][staged]") {
  const fs::path dir = fresh_dir("staged-link");
  fs::create_directories(dir / "elsewhere");
  put(dir / "elsewhere/keep.txt", "precious");
  fs::create_directory_symlink(dir / "elsewhere", dir / "report");
  CHECK_THROWS_WITH(io::StagedFolder(dir / "report"), Contains("symbolic link"));
  fs::remove(dir / "report");
  {
    io::StagedFolder staged(dir / "report");
    io::write_file_atomic(staged.path() / "index.html", "x");
    fs::create_directory_symlink(dir / "elsewhere", dir / "report");  // planted meanwhile
    CHECK_THROWS_WITH(staged.commit(), Contains("symbolic link"));
  }
  CHECK(fs::is_symlink(dir / "report"));
  CHECK(names_in(dir / "elsewhere") == std::set<std::string>{"keep.txt"});
  CHECK(names_in(dir) == std::set<std::string>{"elsewhere", "report"});
  fs::remove_all(dir);
}

TEST_CASE("a run killed at any step of a folder swap leaves a complete folder after cleanup",
          "[io][safe-write][interrupt][staged]") {
  struct Case {
    const char* step;
    bool two_renames;
    const char* expected;  // what report/a.txt holds once the next run has cleaned up
  };
  for (const Case& c : {Case{"staged", false, "old"}, Case{"swapped", false, "new"},
                        Case{"staged", true, "old"}, Case{"old-moved", true, "old"}}) {
    INFO(c.step << (c.two_renames ? " (two renames)" : ""));
    const fs::path dir = fresh_dir("kill-folder");
    {
      io::StagedFolder s(dir / "report");
      io::write_file_atomic(s.path() / "a.txt", "old");
      s.commit();
    }
    io::testing::force_two_renames(c.two_renames);
    CHECK(run_until_step(c.step, [&] {
            io::StagedFolder s(dir / "report");
            io::write_file_atomic(s.path() / "a.txt", "new");
            s.commit();
          }) == 42);
    io::testing::force_two_renames(false);
    CHECK(names_in(dir).size() >= 2);  // something was left behind
    { const io::OutputLock next_run(dir); }
    CHECK(names_in(dir) == std::set<std::string>{"report"});
    CHECK(slurp(dir / "report/a.txt") == c.expected);
    fs::remove_all(dir);
  }
}

TEST_CASE("cleanup removes only what dead writers left", "[io][safe-write][stale]") {
  const fs::path dir = fresh_dir("stale");
  const std::string dead = std::to_string(dead_pid());
  fs::create_directories(dir / (".report.staging-" + dead + "-abcd1234") / "frames");
  fs::create_directories(dir / (".report.partial-" + dead + "-0"));  // 0.1's staging name
  fs::create_directories(dir / "scenario");
  put(dir / "scenario" / (".trajectory.csv.tmp-" + dead + "-0123456789ab"), "half");
  put(dir / "scenario" / ("events.json.tmp-" + dead + "-3"), "half");  // 0.1's temporary name
  // Not ours, or not dead: kept.
  put(dir / ".gitignore", "*");
  fs::create_directories(dir / ".cache");
  put(dir / "scenario/trajectory.csv", "rows");
  io::StagedFolder live(dir / "other");  // this process's, locked
  const std::string live_name = live.path().filename().string();
  CHECK(io::remove_stale_outputs(dir) == 4);
  CHECK(names_in(dir) == std::set<std::string>{".gitignore", ".cache", "scenario", live_name});
  CHECK(names_in(dir / "scenario") == std::set<std::string>{"trajectory.csv"});
  fs::remove_all(dir);
}

TEST_CASE("concurrent writers of one file leave one whole version and readers see only whole ones",
          "[io][safe-write][concurrency]") {
  const fs::path dir = fresh_dir("concurrent");
  const fs::path file = dir / "summary.json";
  auto version = [](int writer) { return std::string(20000 + writer * 1000, char('a' + writer)); };
  io::write_file_atomic(file, version(0));
  std::atomic<bool> done{false};
  std::atomic<int> torn{0};
  std::thread reader([&] {
    while (!done) {
      const std::string s = slurp(file);
      bool whole = false;
      for (int w = 0; w < 4; ++w) whole |= s == version(w);
      if (!whole) ++torn;
    }
  });
  std::vector<std::thread> writers;
  for (int w = 0; w < 4; ++w) {
    writers.emplace_back([&, w] {
      for (int k = 0; k < 30; ++k) io::write_file_atomic(file, version(w));
    });
  }
  for (std::thread& t : writers) t.join();
  done = true;
  reader.join();
  CHECK(torn == 0);
  CHECK(names_in(dir) == std::set<std::string>{"summary.json"});
  fs::remove_all(dir);
}

TEST_CASE("a second run on the same output folder waits for the first", "[io][safe-write][lock]") {
  const fs::path dir = fresh_dir("lock");
  int ready[2];
  REQUIRE(::pipe(ready) == 0);
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(ready[0]);
    const io::OutputLock lock(dir);
    [[maybe_unused]] const auto n = ::write(ready[1], "x", 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    io::write_file_atomic(dir / "first.txt", "done");
    ::_exit(0);
  }
  ::close(ready[1]);
  char c = 0;
  REQUIRE(::read(ready[0], &c, 1) == 1);  // the child holds the lock now
  std::string notice;
  {
    const io::OutputLock lock(dir, [&](const std::string& m) { notice = m; });
    CHECK(fs::exists(dir / "first.txt"));  // the whole first run came before
  }
  ::waitpid(child, nullptr, 0);
  CHECK_THAT(notice, Contains("waiting for another vochart run") && Contains(dir.string()));
  // No wait, no notice.
  notice.clear();
  {
    const io::OutputLock again(dir, [&](const std::string& m) { notice = m; });
  }
  CHECK(notice.empty());
  ::close(ready[0]);
  fs::remove_all(dir);
}
