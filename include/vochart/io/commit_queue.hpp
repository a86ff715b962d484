#pragma once
// Staged folders committed on a thread of their own: a batch's workers go on computing while the
// disk catches up, and folders queued together share one filesystem sync.

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "vochart/io/safe_write.hpp"

namespace vochart::io {

class CommitQueue {
 public:
  CommitQueue();
  /// Commits what is still queued; errors without a slot are dropped (the owner is leaving on
  /// another).
  ~CommitQueue();
  CommitQueue(const CommitQueue&) = delete;
  CommitQueue& operator=(const CommitQueue&) = delete;

  /// Commits `folder` soon, after every folder pushed before it. Its commit's error goes to
  /// `*error` when given (read it after finish()), else finish() throws it.
  void push(std::unique_ptr<StagedFolder> folder, std::exception_ptr* error = nullptr);
  /// Waits until every pushed folder is committed; throws the first error without a slot.
  void finish();

 private:
  struct Queued {
    std::unique_ptr<StagedFolder> folder;
    std::exception_ptr* error;
  };
  void run();
  void commit_round(std::vector<Queued>& round);

  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::vector<Queued> queued_;
  bool busy_ = false;
  bool stopping_ = false;
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace vochart::io
