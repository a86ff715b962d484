#include "vochart/core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace vochart;

namespace {

// The most jobs seen running at once.
struct Concurrency {
  std::atomic<int> busy{0}, most{0};
  void enter() {
    const int now = ++busy;
    int m = most.load();
    while (now > m && !most.compare_exchange_weak(m, now)) {
    }
  }
  void leave() { --busy; }
};

void short_pause(std::size_t i) {
  std::this_thread::sleep_for(std::chrono::microseconds((i * 7919) % 300));
}

}  // namespace

TEST_CASE("every job runs exactly once, on at most the threads asked for", "[core][parallel]") {
  for (std::size_t threads : {1u, 2u, 3u, 8u}) {
    for (std::size_t n : {0u, 1u, 2u, 57u}) {
      INFO(n << " jobs on " << threads << " threads");
      std::vector<std::atomic<int>> runs(n);
      Concurrency c;
      std::mutex mutex;
      std::set<std::thread::id> ids;
      run_parallel(n, threads, [&](std::size_t i) {
        c.enter();
        {
          const std::lock_guard lock(mutex);
          ids.insert(std::this_thread::get_id());
        }
        short_pause(i);
        ++runs[i];
        c.leave();
      });
      for (std::size_t i = 0; i < n; ++i) CHECK(runs[i] == 1);
      CHECK(static_cast<std::size_t>(c.most.load()) <= threads);
      CHECK(ids.size() <= std::max<std::size_t>(1, std::min(n, threads)));
      if (n == 1) CHECK(*ids.begin() == std::this_thread::get_id());  // no thread for one job
    }
  }
}

TEST_CASE("failed jobs do not stop the others, each error is kept, the first is rethrown",
          "[core][parallel]") {
  std::atomic<int> done{0};
  const auto errors = run_parallel_collect(40, 4, [&](std::size_t i) {
    short_pause(i);
    if (i % 10 == 3) throw std::runtime_error("job " + std::to_string(i));
    ++done;
  });
  CHECK(done == 36);
  REQUIRE(errors.size() == 40);
  for (std::size_t i = 0; i < errors.size(); ++i) {
    INFO(i);
    CHECK(static_cast<bool>(errors[i]) == (i % 10 == 3));
  }
  CHECK_THROWS_WITH(run_parallel(40, 4,
                                 [&](std::size_t i) {
                                   short_pause(i);
                                   if (i == 13 || i == 27)
                                     throw std::runtime_error("job " + std::to_string(i));
                                 }),
                    "job 13");
}

TEST_CASE("the ordered run hands every value over in order while producing in parallel",
          "[core][parallel]") {
  std::vector<std::size_t> seen;
  Concurrency c;
  run_ordered<std::size_t>(
      200, 4,
      [&](std::size_t i, std::size_t& out) {
        c.enter();
        short_pause(i);
        out = i * i;
        c.leave();
      },
      [&](std::size_t i, std::size_t& v) {
        CHECK(v == i * i);
        seen.push_back(i);
      });
  REQUIRE(seen.size() == 200);
  for (std::size_t i = 0; i < seen.size(); ++i) CHECK(seen[i] == i);
  CHECK(c.most.load() > 1);
  CHECK(c.most.load() <= 4);
}

TEST_CASE("the ordered run consumes on the calling thread and recycles consumed values",
          "[core][parallel]") {
  const std::thread::id caller = std::this_thread::get_id();
  std::size_t fresh = 0, consumed = 0;
  std::mutex mutex;
  run_ordered<std::vector<int>>(
      100, 3,
      [&](std::size_t i, std::vector<int>& value) {
        if (value.empty()) {
          const std::lock_guard lock(mutex);
          ++fresh;
        }
        value.assign(1000, static_cast<int>(i));
      },
      [&](std::size_t i, std::vector<int>& value) {
        CHECK(std::this_thread::get_id() == caller);
        CHECK(value.front() == static_cast<int>(i));
        ++consumed;
      });
  CHECK(consumed == 100);
  // At most one window of fresh values (2 per thread) plus those in flight: the rest reused.
  CHECK(fresh <= 2 * 3 + 3);
}

TEST_CASE("the ordered run stops at the first failure of either side and rethrows it",
          "[core][parallel]") {
  std::size_t consumed = 0;
  CHECK_THROWS_WITH(run_ordered<int>(
                        100, 2,
                        [](std::size_t i, int& out) {
                          if (i == 30) throw std::runtime_error("frame 30 failed");
                          out = static_cast<int>(i);
                        },
                        [&](std::size_t, int&) { ++consumed; }),
                    "frame 30 failed");
  CHECK(consumed <= 30);

  std::atomic<std::size_t> produced{0};
  CHECK_THROWS_WITH(run_ordered<int>(
                        1000, 2, [&](std::size_t, int&) { ++produced; },
                        [](std::size_t i, int&) {
                          if (i == 5) throw std::runtime_error("encoder stopped");
                        }),
                    "encoder stopped");
  CHECK(produced < 1000);  // the workers stopped too, within a window of the failure
}

TEST_CASE("no jobs is no work", "[core][parallel]") {
  bool called = false;
  run_parallel(0, 4, [&](std::size_t) { called = true; });
  run_ordered<int>(
      0, 4, [&](std::size_t, int&) { called = true; }, [&](std::size_t, int&) { called = true; });
  CHECK_FALSE(called);
  CHECK(default_jobs() >= 1);
}

namespace {

// A job that adds `fanout` parts, each of which does the same down to `depth` 0; counts runs.
void add_tree(JobQueue& jobs, std::atomic<int>& runs, int depth, int fanout) {
  ++runs;
  if (depth == 0) return;
  std::vector<JobQueue::Job> parts;
  for (int k = 0; k < fanout; ++k) {
    parts.push_back([&jobs, &runs, depth, fanout] { add_tree(jobs, runs, depth - 1, fanout); });
  }
  jobs.add_next(std::move(parts));
}

}  // namespace

TEST_CASE("a job queue runs every job, also those its jobs add, then returns", "[core][parallel]") {
  for (std::size_t threads : {1u, 2u, 3u, 8u}) {
    INFO(threads << " threads");
    JobQueue jobs;
    std::atomic<int> runs{0};
    Concurrency c;
    for (int root = 0; root < 5; ++root) {
      jobs.add([&] {
        c.enter();
        add_tree(jobs, runs, 3, 3);  // 1 + 3 + 9 + 27 jobs
        c.leave();
      });
    }
    jobs.run(threads);
    CHECK(runs == 5 * 40);
    CHECK(static_cast<std::size_t>(c.most.load()) <= threads);
    jobs.run(threads);  // dry: returns at once
    CHECK(runs == 5 * 40);
  }
}

TEST_CASE("a job's parts come before new jobs, on the thread that ran it", "[core][parallel]") {
  SECTION("one thread: depth first") {
    JobQueue jobs;
    std::vector<std::string> order;
    jobs.add([&] {
      order.push_back("a");
      jobs.add_next({[&] { order.push_back("a1"); },
                     [&] {
                       order.push_back("a2");
                       jobs.add_next({[&] { order.push_back("a2x"); }});
                     }});
    });
    jobs.add([&] { order.push_back("b"); });
    jobs.run(1);
    CHECK(order == std::vector<std::string>{"a", "a1", "a2", "a2x", "b"});
  }
  SECTION("two threads: each does its own parts before new jobs, new jobs before another's") {
    // A job with slow parts, then quick new jobs: the other thread must take every new job
    // before it helps with the parts, and the parts' thread must start no new job while its
    // parts wait. Whatever the timing, the order the rule gives holds.
    JobQueue jobs;
    std::mutex mutex;
    struct Start {
      std::thread::id thread;
      std::string name;
    };
    std::vector<Start> starts;
    const auto record = [&](const std::string& name) {
      const std::lock_guard lock(mutex);
      starts.push_back({std::this_thread::get_id(), name});
    };
    jobs.add([&] {
      record("parent");
      std::vector<JobQueue::Job> parts;
      for (int k = 0; k < 6; ++k) {
        parts.push_back([&, k] {
          record("part" + std::to_string(k));
          std::this_thread::sleep_for(std::chrono::milliseconds(15));
        });
      }
      jobs.add_next(std::move(parts));
    });
    for (int k = 0; k < 6; ++k) {
      jobs.add([&, k] {
        record("new" + std::to_string(k));
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      });
    }
    jobs.run(2);
    REQUIRE(starts.size() == 13);
    const std::thread::id parent = std::find_if(starts.begin(), starts.end(), [](const Start& s) {
                                     return s.name == "parent";
                                   })->thread;
    std::size_t parts_started = 0, new_started = 0;
    for (const Start& s : starts) {
      INFO(s.name);
      if (s.name.rfind("part", 0) == 0) {
        if (s.thread != parent) CHECK(new_started == 6);  // taken only once no new job is left
        ++parts_started;
      } else if (s.name.rfind("new", 0) == 0) {
        if (s.thread == parent) CHECK(parts_started == 6);  // only once its parts are all taken
        ++new_started;
      }
    }
  }
}

TEST_CASE("a thread out of work takes the parts of another's job", "[core][parallel]") {
  // Two parts that each wait for the other to start: only two threads running them finish
  // without the timeout; nothing else is queued, so the idle thread must take one.
  JobQueue jobs;
  std::mutex mutex;
  std::condition_variable changed;
  int started = 0;
  bool met = true;
  std::set<std::thread::id> ids;
  const auto part = [&] {
    std::unique_lock lock(mutex);
    ids.insert(std::this_thread::get_id());
    ++started;
    changed.notify_all();
    met = changed.wait_for(lock, std::chrono::seconds(10), [&] { return started == 2; }) && met;
  };
  jobs.add([&] { jobs.add_next({part, part}); });
  jobs.run(2);
  CHECK(met);
  CHECK(ids.size() == 2);
}

TEST_CASE("a job queue's failed job ends nothing else, and the first error is rethrown",
          "[core][parallel]") {
  JobQueue jobs;
  std::atomic<int> runs{0};
  jobs.add([&] {
    ++runs;
    jobs.add_next({[&] { ++runs; }, [] { throw std::runtime_error("part failed"); }});
  });
  for (int k = 0; k < 6; ++k) jobs.add([&] { ++runs; });
  CHECK_THROWS_WITH(jobs.run(2), "part failed");
  CHECK(runs == 8);
  jobs.add([&] { ++runs; });  // usable again
  jobs.run(2);
  CHECK(runs == 9);
}
