#pragma once
// Uninitialised storage for pixels and their encodings, kept and reused as it grows, never
// zero-filled (core/huge_pages.hpp says why): a compressor's output bound is reserved whole but
// only the part written is ever touched.

#include <cstddef>
#include <cstdint>
#include <span>

#include "vochart/core/huge_pages.hpp"

namespace vochart::image {

class LargeBuffer {
 public:
  LargeBuffer() = default;
  ~LargeBuffer() { free_huge_pages(data_, capacity_); }
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;

  /// `bytes` of storage. The contents are unspecified when the buffer had to grow, else kept;
  /// the span is valid until the next call.
  std::span<std::uint8_t> resize(std::size_t bytes) {
    if (bytes > capacity_) {
      free_huge_pages(data_, capacity_);
      data_ = nullptr;
      capacity_ = 0;
      data_ = static_cast<std::uint8_t*>(allocate_huge_pages(bytes));
      capacity_ = bytes;
    }
    return {data_, bytes};
  }
  std::uint8_t* data() { return data_; }
  std::size_t capacity() const { return capacity_; }

 private:
  std::uint8_t* data_ = nullptr;
  std::size_t capacity_ = 0;
};

}  // namespace vochart::image
