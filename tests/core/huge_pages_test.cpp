#include "vochart/core/huge_pages.hpp"

#include <catch2/catch.hpp>
#include <cstdint>
#include <numeric>
#include <vector>

using namespace vochart;

namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

std::uintptr_t address(const void* p) { return reinterpret_cast<std::uintptr_t>(p); }

}  // namespace

TEST_CASE("huge-page memory: every size is usable, blocks from 2 MB start on a 2 MB boundary",
          "[core][memory]") {
  for (std::size_t bytes : {std::size_t{0}, std::size_t{1}, std::size_t{4096}, 2 * kMiB - 1,
                            2 * kMiB, 2 * kMiB + 1, 19 * kMiB + 12345}) {
    INFO(bytes << " bytes");
    void* p = allocate_huge_pages(bytes);
    REQUIRE(p != nullptr);
    CHECK(address(p) % alignof(std::max_align_t) == 0);
    if (bytes >= 2 * kMiB) CHECK(address(p) % (2 * kMiB) == 0);
    // Every byte is ours: write the first, the last and one per page, and read them back.
    auto* b = static_cast<unsigned char*>(p);
    for (std::size_t i = 0; i < bytes; i += 4096) b[i] = static_cast<unsigned char>(i / 4096);
    if (bytes > 0) b[bytes - 1] = 0xA5;
    for (std::size_t i = 0; i + 1 < bytes; i += 4096)
      CHECK(b[i] == static_cast<unsigned char>(i / 4096));
    if (bytes > 0) CHECK(b[bytes - 1] == 0xA5);
    free_huge_pages(p, bytes);
  }
  free_huge_pages(nullptr, 0);
}

TEST_CASE("a vector on the huge-page allocator behaves as a std::vector", "[core][memory]") {
  std::vector<double, HugePageAllocator<double>> v;
  v.reserve(3 * kMiB / sizeof(double));
  CHECK(address(v.data()) % (2 * kMiB) == 0);
  for (int i = 0; i < 1'000'000; ++i) v.push_back(i * 0.5);
  CHECK(v.size() == 1'000'000);
  CHECK(std::accumulate(v.begin(), v.end(), 0.0) == Approx(0.5 * 999'999.0 * 1'000'000.0 / 2));
  const auto copy = v;
  CHECK(copy == v);
  CHECK_THROWS_AS(HugePageAllocator<double>().allocate(static_cast<std::size_t>(-1) / 4),
                  std::bad_array_new_length);
}

TEST_CASE("a freed block of megabytes comes back for the next request of a similar size",
          "[core][memory]") {
  void* a = allocate_huge_pages(19 * kMiB);
  free_huge_pages(a, 19 * kMiB);
  void* b = allocate_huge_pages(18 * kMiB + 5);  // rounds to the same 2 MB pages
  CHECK(b == a);
  // One far smaller is not served from it (it would hold memory it does not use).
  void* c = allocate_huge_pages(4 * kMiB);
  CHECK(c != b);
  free_huge_pages(c, 4 * kMiB);
  free_huge_pages(b, 18 * kMiB + 5);
}
