#include "vochart/core/parallel.hpp"

#include <algorithm>
#include <iterator>
#include <utility>

namespace vochart {

std::size_t default_jobs() { return std::max(1u, std::thread::hardware_concurrency()); }

namespace detail {

ThreadGroup::ThreadGroup(std::size_t count, const std::function<void()>& body,
                         std::function<void()> stop)
    : stop_(std::move(stop)) {
  try {
    threads_.reserve(count);
    for (std::size_t t = 0; t < count; ++t) threads_.emplace_back(body);
  } catch (...) {
    stop_();
    join();
    throw;
  }
}

ThreadGroup::~ThreadGroup() {
  if (threads_.empty()) return;
  stop_();
  join();
}

void ThreadGroup::join() {
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
  threads_.clear();
}

}  // namespace detail

namespace {

// The queue and worker index of the JobQueue::run the calling thread works for, if any.
struct Worker {
  const JobQueue* queue = nullptr;
  std::size_t index = 0;
};
thread_local Worker current_worker;

}  // namespace

void JobQueue::add(Job job) {
  {
    const std::lock_guard lock(mutex_);
    shared_.push_back(std::move(job));
  }
  changed_.notify_one();
}

void JobQueue::add_next(std::vector<Job> jobs) {
  {
    const std::lock_guard lock(mutex_);
    std::deque<Job>& to = current_worker.queue == this ? own_[current_worker.index] : shared_;
    to.insert(to.begin(), std::make_move_iterator(jobs.begin()),
              std::make_move_iterator(jobs.end()));
  }
  changed_.notify_all();
}

void JobQueue::run(std::size_t threads) {
  threads = std::max<std::size_t>(threads, 1);
  {
    const std::lock_guard lock(mutex_);
    if (shared_.empty()) return;
    own_.assign(threads, {});
    stop_ = false;
  }
  // Every thread starts, even with fewer jobs queued: the jobs may add more.
  std::atomic<std::size_t> next_worker{1};
  const auto halt = [this] {
    {
      const std::lock_guard lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
  };
  try {
    detail::ThreadGroup helpers(
        threads - 1, [&] { work(next_worker++); }, halt);
    work(0);
    helpers.join();
  } catch (...) {  // a thread could not be started: the batch is dropped whole
    const std::lock_guard lock(mutex_);
    shared_.clear();
    own_.clear();
    error_ = nullptr;
    throw;
  }
  const std::lock_guard lock(mutex_);
  own_.clear();
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

// Under the lock: the worker's own parts first, then a new job, then another worker's parts.
std::optional<JobQueue::Job> JobQueue::take(std::size_t worker) {
  std::deque<Job>* from = nullptr;
  if (!own_[worker].empty()) {
    from = &own_[worker];
  } else if (!shared_.empty()) {
    from = &shared_;
  } else {
    for (std::deque<Job>& other : own_) {
      if (!other.empty()) {
        from = &other;
        break;
      }
    }
  }
  if (from == nullptr) return std::nullopt;
  Job job = std::move(from->front());
  from->pop_front();
  return job;
}

void JobQueue::work(std::size_t worker) {
  const Worker outer = std::exchange(current_worker, Worker{this, worker});
  std::unique_lock lock(mutex_);
  for (;;) {
    std::optional<Job> job;
    changed_.wait(lock, [&] { return stop_ || (job = take(worker)) || running_ == 0; });
    if (!job) break;  // stopped, or nothing queued and nothing running
    ++running_;
    lock.unlock();
    try {
      (*job)();
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      lock.unlock();
    }
    job.reset();  // its captures go before the count says it is done
    lock.lock();
    --running_;
    // A waiting thread must see the last running job end, even when it added nothing.
    if (running_ == 0) changed_.notify_all();
  }
  lock.unlock();
  changed_.notify_all();
  current_worker = outer;
}

}  // namespace vochart
