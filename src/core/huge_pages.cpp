#include "vochart/core/huge_pages.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdlib>
#include <mutex>
#include <vector>

namespace vochart {

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
// Enough for what two threads of a batch free between scenarios (a history, a canvas, PNG rows
// and stream each), small next to what they use.
constexpr std::size_t kKeptBlocks = 8;
constexpr std::size_t kKeptBytes = std::size_t{256} << 20;

std::size_t rounded(std::size_t bytes) { return (bytes + kHugePage - 1) / kHugePage * kHugePage; }

struct Block {
  void* p;
  std::size_t size;
};

class Kept {
 public:
  // The smallest kept block of at least `size` and at most half again as large.
  void* take(std::size_t size) {
    const std::lock_guard lock(mutex_);
    auto best = blocks_.end();
    for (auto it = blocks_.begin(); it != blocks_.end(); ++it) {
      if (it->size >= size && it->size <= size + size / 2 &&
          (best == blocks_.end() || it->size < best->size))
        best = it;
    }
    if (best == blocks_.end()) return nullptr;
    void* p = best->p;
    bytes_ -= best->size;
    blocks_.erase(best);
    return p;
  }
  void keep(Block block) {
    // Room for every block that can be dropped, made first: once `block` is listed, nothing may
    // throw (the caller would free it while it is still listed).
    std::vector<void*> dropped;
    dropped.reserve(kKeptBlocks + 1);
    {
      const std::lock_guard lock(mutex_);
      blocks_.push_back(block);
      bytes_ += block.size;
      while (blocks_.size() > kKeptBlocks || bytes_ > kKeptBytes) {  // the oldest go first
        dropped.push_back(blocks_.front().p);
        bytes_ -= blocks_.front().size;
        blocks_.erase(blocks_.begin());
      }
    }
    for (void* p : dropped) std::free(p);
  }

 private:
  std::mutex mutex_;
  std::vector<Block> blocks_;
  std::size_t bytes_ = 0;
};

// Never destroyed: memory of objects destroyed at exit, in any order, may still come back.
Kept& kept() {
  static Kept* const k = new Kept;
  return *k;
}

}  // namespace

void* allocate_huge_pages(std::size_t bytes) {
  if (bytes < kHugePage) {
    void* p = std::malloc(std::max<std::size_t>(bytes, 1));
    if (p == nullptr) throw std::bad_alloc();
    return p;
  }
  const std::size_t size = rounded(bytes);
  if (void* p = kept().take(size)) return p;
  // aligned_alloc wants a multiple of the alignment; huge pages want whole aligned 2 MB spans.
  void* p = std::aligned_alloc(kHugePage, size);
  if (p == nullptr) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  madvise(p, size, MADV_HUGEPAGE);
#endif
  return p;
}

void free_huge_pages(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes < kHugePage) {
    std::free(p);
    return;
  }
  // A block taken for a smaller request is remembered at that request's size: never more than
  // it holds.
  try {
    kept().keep({p, rounded(bytes)});
  } catch (...) {  // no room to remember it: give it back
    std::free(p);
  }
}

}  // namespace vochart
