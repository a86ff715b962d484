// The commit queue: staged folders committed on a thread of their own, a filesystem sync shared
// by the folders queued together, errors kept for finish(), nothing left uncommitted.
#include "vochart/io/commit_queue.hpp"

#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "support/files.hpp"
#include "vochart/io/safe_write.hpp"

using namespace vochart;
using vochart::test::fresh_dir;
using vochart::test::slurp;
namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::size_t entries_in(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

// A staged folder `name` holding name.txt with `text`.
std::unique_ptr<io::StagedFolder> staged(const fs::path& dir, const std::string& name,
                                         const std::string& text) {
  auto folder = std::make_unique<io::StagedFolder>(dir / name);
  io::write_file_atomic(folder->path() / (name + ".txt"), text);
  return folder;
}

// A staged folder "bad" whose target became a link to dir/elsewhere after it was made: its swap
// is refused.
std::unique_ptr<io::StagedFolder> refused_at_swap(const fs::path& dir) {
  fs::create_directories(dir / "elsewhere");
  auto bad = staged(dir, "bad", "never shown");
  fs::create_directory_symlink(dir / "elsewhere", dir / "bad");
  return bad;
}

std::atomic<int> g_syncs{0}, g_swaps{0};

void count_steps(const char* step) {
  if (std::string_view(step) == "folder-synced") ++g_syncs;
  if (std::string_view(step) == "staged") ++g_swaps;
}

}  // namespace

TEST_CASE("queued folders are all committed by finish(), each synced before its swap",
          "[io][safe-write][staged]") {
  const fs::path dir = fresh_dir("all");
  fs::create_directories(dir / "r3");
  std::ofstream(dir / "r3/old.txt") << "old";
  g_syncs = 0;
  g_swaps = 0;
  io::testing::set_fault_hook(count_steps);
  {
    io::CommitQueue commits;
    for (int i = 0; i < 6; ++i) {
      const std::string name = "r" + std::to_string(i);
      commits.push(staged(dir, name, "text " + name));
    }
    commits.finish();
    // Every folder is in place when finish() returns, the old r3 replaced whole.
    for (int i = 0; i < 6; ++i) {
      const std::string name = "r" + std::to_string(i);
      CHECK(slurp(dir / name / (name + ".txt")) == "text " + name);
    }
    CHECK_FALSE(fs::exists(dir / "r3/old.txt"));
    CHECK(entries_in(dir) == 6);  // no staging folder left
    CHECK(g_swaps == 6);
    // One sync per round of queued folders, none skipped: at least one, at most one each.
    CHECK(g_syncs >= 1);
    CHECK(g_syncs <= 6);
    commits.push(staged(dir, "later", "after a finish"));
    commits.finish();
    CHECK(slurp(dir / "later/later.txt") == "after a finish");
  }
  io::testing::set_fault_hook(nullptr);
  fs::remove_all(dir);
}

namespace {

// The commit steps in order, and a first sync held until the test lets it go.
std::mutex g_mutex;
std::condition_variable g_changed;
std::vector<std::string> g_steps;
bool g_hold_first_sync = false;

void record_steps(const char* step) {
  std::unique_lock lock(g_mutex);
  const std::string_view name(step);
  if (name != "folder-synced" && name != "staged") return;
  g_steps.emplace_back(step);
  g_changed.notify_all();
  if (name == "folder-synced" && g_steps.size() == 1) {
    g_changed.wait_for(lock, std::chrono::seconds(10), [] { return !g_hold_first_sync; });
  }
}

}  // namespace

TEST_CASE("folders queued while a sync runs share the next sync, and each swap follows one",
          "[io][safe-write][staged]") {
  const fs::path dir = fresh_dir("rounds");
  {
    const std::lock_guard lock(g_mutex);
    g_steps.clear();
    g_hold_first_sync = true;
  }
  io::testing::set_fault_hook(record_steps);
  io::CommitQueue commits;
  commits.push(staged(dir, "first", "1"));
  {
    std::unique_lock lock(g_mutex);  // the committer is inside the first sync now
    REQUIRE(g_changed.wait_for(lock, std::chrono::seconds(10), [] { return !g_steps.empty(); }));
  }
  for (const char* name : {"a", "b", "c"}) commits.push(staged(dir, name, name));
  {
    const std::lock_guard lock(g_mutex);
    g_hold_first_sync = false;
  }
  g_changed.notify_all();
  commits.finish();
  io::testing::set_fault_hook(nullptr);
  CHECK(g_steps == std::vector<std::string>{"folder-synced", "staged", "folder-synced", "staged",
                                            "staged", "staged"});
  for (const char* name : {"first", "a", "b", "c"})
    CHECK(fs::exists(dir / name / (std::string(name) + ".txt")));
  fs::remove_all(dir);
}

TEST_CASE("a commit error reaches finish(), and the other folders are committed",
          "[io][safe-write][staged][links]") {
  const fs::path dir = fresh_dir("error");
  io::CommitQueue commits;
  auto bad = refused_at_swap(dir);
  commits.push(staged(dir, "first", "1"));
  commits.push(std::move(bad));
  commits.push(staged(dir, "last", "3"));
  CHECK_THROWS_WITH(commits.finish(), Contains("bad") && Contains("symbolic link"));
  CHECK(slurp(dir / "first/first.txt") == "1");
  CHECK(slurp(dir / "last/last.txt") == "3");
  CHECK(fs::is_symlink(dir / "bad"));
  CHECK(entries_in(dir / "elsewhere") == 0);
  CHECK(entries_in(dir) == 4);  // elsewhere, bad, first, last: the failed staging is removed
  commits.finish();             // the error was reported once
  fs::remove_all(dir);
}

TEST_CASE("a commit error with a slot goes to its slot, not to finish()",
          "[io][safe-write][staged][links]") {
  const fs::path dir = fresh_dir("slot");
  io::CommitQueue commits;
  std::exception_ptr first_error, bad_error;
  auto bad = refused_at_swap(dir);
  commits.push(staged(dir, "first", "1"), &first_error);
  commits.push(std::move(bad), &bad_error);
  CHECK_NOTHROW(commits.finish());
  CHECK_FALSE(first_error);
  REQUIRE(bad_error);
  CHECK_THROWS_WITH(std::rethrow_exception(bad_error), Contains("symbolic link"));
  CHECK(slurp(dir / "first/first.txt") == "1");
  fs::remove_all(dir);
}

TEST_CASE("a commit queue left without finish() still commits what it holds",
          "[io][safe-write][staged]") {
  // A batch that fails on one scenario keeps the folders of the scenarios done before.
  const fs::path dir = fresh_dir("unwind");
  {
    io::CommitQueue commits;
    for (int i = 0; i < 3; ++i) commits.push(staged(dir, "s" + std::to_string(i), "done"));
  }
  for (int i = 0; i < 3; ++i)
    CHECK(slurp(dir / ("s" + std::to_string(i)) / ("s" + std::to_string(i) + ".txt")) == "done");
  CHECK(entries_in(dir) == 3);
  fs::remove_all(dir);
}
