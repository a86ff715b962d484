#pragma once
// Memory of megabytes that is written once, front to back (a run's history, pixels and their
// encodings). A fresh page costs a fault on first touch and the kernel zeroes it, which on a
// virtual machine costs more than writing it: blocks of 2 MB or more are aligned to and advised
// for transparent huge pages (one fault per 2 MB instead of per 4 KB), and a few freed ones are
// kept for the next of a similar size (a batch's scenarios ask for the same sizes over and over).
// The advice is only advice: where the kernel has no huge pages the memory works the same.

#include <cstddef>
#include <new>

namespace vochart {

/// `bytes` of uninitialised memory; std::bad_alloc when none. Thread-safe.
void* allocate_huge_pages(std::size_t bytes);
/// Frees what allocate_huge_pages(bytes) returned (nullptr is ignored); the same `bytes`.
void free_huge_pages(void* p, std::size_t bytes) noexcept;

/// A standard allocator over allocate_huge_pages, for a std::vector that grows to megabytes.
template <class T>
struct HugePageAllocator {
  using value_type = T;
  HugePageAllocator() = default;
  template <class U>
  explicit HugePageAllocator(const HugePageAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > static_cast<std::size_t>(-1) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_huge_pages(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t n) noexcept { free_huge_pages(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const HugePageAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace vochart
