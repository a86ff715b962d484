#include "vochart/image/large_buffer.hpp"

#include <catch2/catch.hpp>
#include <cstring>

using vochart::image::LargeBuffer;

TEST_CASE("a large buffer keeps its memory and contents while it does not grow",
          "[image][memory]") {
  LargeBuffer b;
  CHECK(b.capacity() == 0);
  CHECK(b.resize(0).empty());
  const auto first = b.resize(5'000'000);
  CHECK(first.size() == 5'000'000);
  std::memset(first.data(), 7, first.size());
  const std::uint8_t* at = first.data();
  // Smaller and equal sizes reuse the same bytes, contents kept.
  const auto smaller = b.resize(1000);
  CHECK(smaller.data() == at);
  CHECK(smaller.size() == 1000);
  CHECK(smaller[999] == 7);
  CHECK(b.resize(5'000'000).data() == at);
  CHECK(b.resize(5'000'000)[4'999'999] == 7);
  // Growing gives room for the new size; the buffer then reports it.
  const auto grown = b.resize(12'000'000);
  CHECK(grown.size() == 12'000'000);
  CHECK(b.capacity() >= 12'000'000);
  grown[11'999'999] = 1;
  CHECK(b.data()[11'999'999] == 1);
}
