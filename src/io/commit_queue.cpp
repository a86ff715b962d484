#include "vochart/io/commit_queue.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <utility>

namespace vochart::io {

namespace {

// The filesystem a folder is on (0 when it cannot be told: synced on its own then).
dev_t device_of(const StagedFolder& folder) {
  struct stat st {};
  return ::stat(folder.path().c_str(), &st) == 0 ? st.st_dev : 0;
}

}  // namespace

CommitQueue::CommitQueue() : thread_([this] { run(); }) {}

CommitQueue::~CommitQueue() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  work_.notify_one();
  thread_.join();
}

void CommitQueue::push(std::unique_ptr<StagedFolder> folder) {
  {
    const std::lock_guard lock(mutex_);
    queued_.push_back(std::move(folder));
  }
  work_.notify_one();
}

void CommitQueue::finish() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return queued_.empty() && !busy_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void CommitQueue::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    work_.wait(lock, [this] { return stopping_ || !queued_.empty(); });
    if (queued_.empty()) return;  // stopping, and nothing left
    std::vector<std::unique_ptr<StagedFolder>> round = std::move(queued_);
    queued_.clear();
    busy_ = true;
    lock.unlock();
    // Every folder of the round was complete when it was pushed: one sync per filesystem puts
    // all of them on disk, then each is swapped in.
    std::vector<dev_t> synced;
    std::exception_ptr first_error;
    for (std::unique_ptr<StagedFolder>& folder : round) {
      try {
        const dev_t dev = device_of(*folder);
        if (dev == 0 || std::find(synced.begin(), synced.end(), dev) == synced.end()) {
          folder->sync();
          synced.push_back(dev);
        }
        folder->publish();
      } catch (...) {
        if (!first_error) first_error = std::current_exception();
      }
      folder.reset();  // an uncommitted one removes its staging folder
    }
    lock.lock();
    if (first_error && !error_) error_ = first_error;
    busy_ = false;
    done_.notify_all();
  }
}

}  // namespace vochart::io
