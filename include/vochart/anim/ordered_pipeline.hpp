#pragma once
// Frames rendered on many threads but consumed in order (a video encoder takes frame k only after
// k − 1): workers produce ahead of the consumer within a window, so memory stays bounded (a few
// frames per thread) while the consumer — here the caller's thread — feeds the encoder. Consumed
// values are recycled into later produce calls: fresh multi-megabyte frames cost page faults
// that, on two cores, made two threads slower than one.

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace vochart::anim {

/// For i = 0..n−1: produce(i, value) fills a value (default-constructed or one already consumed,
/// to be overwritten) on one of up to `threads` worker threads; consume(i, value) sees them in
/// order on the calling thread. The first exception (from either side) is rethrown after the
/// workers have stopped.
template <class T, class Produce, class Consume>
void run_ordered(std::size_t n, std::size_t threads, Produce produce, Consume consume) {
  threads = std::max<std::size_t>(1, std::min(threads, std::max<std::size_t>(n, 1)));
  const std::size_t window = 2 * threads;
  std::vector<std::optional<T>> slots(n);
  std::vector<T> spare;  // consumed values, for reuse
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t next = 0, consumed = 0;
  bool abort = false;
  std::exception_ptr error;

  auto worker = [&] {
    for (;;) {
      std::size_t i = 0;
      T value{};
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return abort || next >= n || next < consumed + window; });
        if (abort || next >= n) return;
        i = next++;
        if (!spare.empty()) {
          value = std::move(spare.back());
          spare.pop_back();
        }
      }
      try {
        produce(i, value);
        const std::lock_guard lock(mutex);
        slots[i].emplace(std::move(value));
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!error) error = std::current_exception();
        abort = true;
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(worker);

  for (std::size_t i = 0; i < n; ++i) {
    std::optional<T> value;
    {
      std::unique_lock lock(mutex);
      changed.wait(lock, [&] { return abort || slots[i].has_value(); });
      if (abort) break;
      value.swap(slots[i]);
    }
    try {
      consume(i, *value);
    } catch (...) {
      const std::lock_guard lock(mutex);
      if (!error) error = std::current_exception();
      abort = true;
    }
    {
      const std::lock_guard lock(mutex);
      consumed = i + 1;
      spare.push_back(std::move(*value));
    }
    changed.notify_all();
    if (abort) break;
  }
  {
    const std::lock_guard lock(mutex);
    abort = true;
  }
  changed.notify_all();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace vochart::anim
