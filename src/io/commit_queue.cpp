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

struct Synced {
  dev_t device;
  std::exception_ptr error;  ///< the sync's, for every folder on the device
};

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

void CommitQueue::push(std::unique_ptr<StagedFolder> folder, std::exception_ptr* error) {
  {
    const std::lock_guard lock(mutex_);
    queued_.push_back({std::move(folder), error});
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
    std::vector<Queued> round = std::move(queued_);
    queued_.clear();
    busy_ = true;
    lock.unlock();
    commit_round(round);
    lock.lock();
    busy_ = false;
    done_.notify_all();
  }
}

// Every folder of the round was complete when it was pushed: one sync per filesystem puts all of
// them on disk, then each is swapped in. A failed sync fails every folder on its filesystem: a
// second sync would not report the write errors the first one did.
void CommitQueue::commit_round(std::vector<Queued>& round) {
  std::vector<Synced> synced;
  for (Queued& q : round) {
    std::exception_ptr failure;
    try {
      const dev_t dev = device_of(*q.folder);
      auto it = std::find_if(synced.begin(), synced.end(),
                             [&](const Synced& s) { return dev != 0 && s.device == dev; });
      if (it == synced.end()) {
        Synced s{dev, nullptr};
        try {
          q.folder->sync();
        } catch (...) {
          s.error = std::current_exception();
        }
        it = synced.insert(synced.end(), s);
      }
      if (it->error) std::rethrow_exception(it->error);
      q.folder->publish();
    } catch (...) {
      failure = std::current_exception();
    }
    q.folder.reset();  // an uncommitted one removes its staging folder
    if (failure) {
      const std::lock_guard lock(mutex_);
      if (q.error != nullptr) {
        *q.error = failure;
      } else if (!error_) {
        error_ = failure;
      }
    }
  }
}

}  // namespace vochart::io
