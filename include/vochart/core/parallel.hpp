#pragma once
// The one way work is spread over threads: a batch of n independent jobs on k threads, either
// unordered (run_parallel: every job runs, each job's exception is kept) or consumed in order on
// the calling thread (run_ordered: a video encoder takes frame k only after frame k - 1), or jobs
// that add jobs (JobQueue: a scenario's figures, queued once it is simulated). All start their
// threads through detail::ThreadGroup; there is no long-lived pool, because every batch here is
// short and the threads cost microseconds next to a job of milliseconds.

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace vochart {

/// Every core of the machine, at least 1: the default for a --jobs option.
std::size_t default_jobs();

namespace detail {

/// Runs `body` on `count` new threads. join() waits for them; the destructor, when join() was
/// not reached (an exception on the calling thread), first calls `stop` so that the bodies
/// return. When a thread cannot be started, `stop` is called, the running ones are joined and
/// the std::system_error is rethrown: no thread outlives the group.
class ThreadGroup {
 public:
  ThreadGroup(std::size_t count, const std::function<void()>& body, std::function<void()> stop);
  ~ThreadGroup();
  ThreadGroup(const ThreadGroup&) = delete;
  ThreadGroup& operator=(const ThreadGroup&) = delete;
  void join();

 private:
  std::vector<std::thread> threads_;
  std::function<void()> stop_;
};

/// `threads` clamped to 1..max(n, 1): no more threads than jobs.
inline std::size_t thread_count(std::size_t n, std::size_t threads) {
  return std::clamp<std::size_t>(threads, 1, std::max<std::size_t>(n, 1));
}

}  // namespace detail

/// Runs job(i) for i = 0..n−1 on up to `threads` threads, the calling thread one of them. Every
/// job runs, whatever the others do; returns each job's exception (null where it succeeded).
template <class Job>
std::vector<std::exception_ptr> run_parallel_collect(std::size_t n, std::size_t threads, Job job) {
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < n; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  detail::ThreadGroup helpers(detail::thread_count(n, threads) - 1, work, [&] { next = n; });
  work();
  helpers.join();
  return errors;
}

/// run_parallel_collect, then the exception of the lowest-numbered failed job is rethrown, so no
/// job is left half done when one fails.
template <class Job>
void run_parallel(std::size_t n, std::size_t threads, Job job) {
  for (const std::exception_ptr& e : run_parallel_collect(n, threads, std::move(job))) {
    if (e) std::rethrow_exception(e);
  }
}

/// Jobs that may add jobs, run on up to `threads` threads until none is queued or running.
/// A job's parts (add_next) go to the thread that runs it and come before its other work: each
/// thread finishes what it started, on memory it allocated (a free from another thread takes
/// the allocating thread's malloc lock), before it starts a new job. A thread with nothing of
/// its own and nothing new takes another thread's parts, so no core idles while work is left.
class JobQueue {
 public:
  using Job = std::function<void()>;

  /// Queued after every job queued so far: before run(), or from a running job.
  void add(Job job);
  /// From a running job: queued, in this order, before the other work of the calling thread.
  /// From elsewhere: before every job queued so far.
  void add_next(std::vector<Job> jobs);
  /// Runs the queue dry, the calling thread one of the threads; not from one of its own jobs.
  /// A job that throws ends nothing else: the first exception is rethrown once every job has
  /// run. When a thread cannot be started, the queued jobs are dropped and the error thrown.
  void run(std::size_t threads);

 private:
  void work(std::size_t worker);
  std::optional<Job> take(std::size_t worker);

  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> shared_;
  std::vector<std::deque<Job>> own_;  ///< each worker's parts of the jobs it ran
  std::size_t running_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

/// For i = 0..n−1: produce(i, value) fills a value on one of `threads` worker threads;
/// consume(i, value) sees the values in order of i on the calling thread. Workers run ahead of
/// the consumer by at most 2·threads values, so memory stays bounded, and consumed values are
/// handed back to later produce calls to be overwritten (fresh multi-megabyte frames cost page
/// faults that made two threads slower than one). The first exception, from either side, stops
/// the batch and is rethrown after the workers have returned.
template <class T, class Produce, class Consume>
void run_ordered(std::size_t n, std::size_t threads, Produce produce, Consume consume) {
  threads = detail::thread_count(n, threads);
  const std::size_t window = 2 * threads;
  std::vector<std::optional<T>> done(n);
  std::vector<T> spare;  // consumed values, for reuse
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0, consumed = 0;
  bool stop = false;
  std::exception_ptr error;
  const auto fail = [&](std::exception_ptr e) {
    const std::lock_guard lock(mutex);
    if (!error) error = std::move(e);
    stop = true;
  };
  const auto halt = [&] {
    {
      const std::lock_guard lock(mutex);
      stop = true;
    }
    changed.notify_all();
  };

  const auto work = [&] {
    for (;;) {
      std::size_t i = 0;
      T value{};
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return stop || next >= n || next < consumed + window; });
        if (stop || next >= n) return;
        i = next++;
        if (!spare.empty()) {
          value = std::move(spare.back());
          spare.pop_back();
        }
      }
      try {
        produce(i, value);
        const std::lock_guard lock(mutex);
        done[i].emplace(std::move(value));
      } catch (...) {
        fail(std::current_exception());
      }
      changed.notify_all();
    }
  };
  detail::ThreadGroup workers(threads, work, halt);

  for (std::size_t i = 0; i < n; ++i) {
    std::optional<T> value;
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return stop || done[i].has_value(); });
      if (stop) break;
      value.swap(done[i]);
    }
    try {
      consume(i, *value);
    } catch (...) {
      fail(std::current_exception());
    }
    {
      const std::lock_guard lock(mutex);
      consumed = i + 1;
      spare.push_back(std::move(*value));
    }
    changed.notify_all();
  }
  halt();
  workers.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace vochart
