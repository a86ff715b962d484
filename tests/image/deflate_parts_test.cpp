// igzip fed in parts (the PNG encoder's fast setting): every split of the input inflates back to
// it with zlib, the bytes depend on the input and the part sizes only, and a stream that needs
// more room than it is given says so instead of writing a broken one.
#include <zlib.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdint>
#include <random>
#include <thread>
#include <vector>

#include "deflate.hpp"
#include "vochart/core/check.hpp"

using namespace vochart;
using image::LargeBuffer;

namespace {

enum class Kind { Noise, Runs, Ramp };

std::vector<std::uint8_t> generated_bytes(std::size_t n, Kind kind, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    switch (kind) {
      case Kind::Noise:
        v[i] = static_cast<std::uint8_t>(rng());
        break;
      case Kind::Runs:  // long runs of a few values: what a chart's rows look like
        v[i] = i > 0 && rng() % 97 != 0 ? v[i - 1] : static_cast<std::uint8_t>(rng() % 4 * 60);
        break;
      case Kind::Ramp:
        v[i] = static_cast<std::uint8_t>(i / 7 + rng() % 3);
        break;
    }
  }
  return v;
}

struct Compressed {
  std::optional<std::size_t> size;
  std::vector<std::uint8_t> bytes;
};

// `in` handed over in parts of `part` bytes (the last shorter), with the encoder's room.
Compressed in_parts(const std::vector<std::uint8_t>& in, std::size_t part,
                    std::optional<std::size_t> room = {}) {
  LargeBuffer out;
  std::size_t at = 0;
  const auto next = [&](std::span<std::uint8_t> buffer) {
    const std::size_t n = std::min({part, buffer.size(), in.size() - at});
    std::copy_n(in.begin() + static_cast<std::ptrdiff_t>(at), n, buffer.begin());
    at += n;
    return n;
  };
  Compressed c;
  c.size = image::detail::zlib_fast_parts(
      in.size(), part, next, room.value_or(image::detail::zlib_fast_room(in.size())), out);
  if (c.size) c.bytes.assign(out.data(), out.data() + *c.size);
  return c;
}

std::vector<std::uint8_t> inflated(const std::vector<std::uint8_t>& zlib, std::size_t size) {
  std::vector<std::uint8_t> out(size + 16);
  uLongf length = static_cast<uLongf>(out.size());
  REQUIRE(uncompress(out.data(), &length, zlib.data(), static_cast<uLong>(zlib.size())) == Z_OK);
  out.resize(length);
  return out;
}

}  // namespace

TEST_CASE("igzip in parts inflates back to its input, however the input is split",
          "[image][deflate]") {
  for (const Kind kind : {Kind::Noise, Kind::Runs, Kind::Ramp}) {
    for (const std::size_t n : {std::size_t{1}, std::size_t{1000}, std::size_t{300'001}}) {
      const std::vector<std::uint8_t> in = generated_bytes(n, kind, static_cast<std::uint32_t>(n));
      for (const std::size_t part : {std::size_t{1}, std::size_t{7}, std::size_t{4096},
                                     std::size_t{65'536}, std::size_t{1} << 20}) {
        if (part == 1 && n > 1000) continue;  // 300 000 calls: slow, and no different
        CAPTURE(static_cast<int>(kind), n, part);
        const Compressed c = in_parts(in, part);
        REQUIRE(c.size);
        CHECK(inflated(c.bytes, n) == in);
        CHECK(*c.size <= image::detail::zlib_fast_room(n));
      }
    }
  }
}

TEST_CASE("igzip in parts compresses what compresses", "[image][deflate]") {
  const std::vector<std::uint8_t> runs = generated_bytes(1 << 20, Kind::Runs, 5);
  const Compressed c = in_parts(runs, 256 << 10);
  REQUIRE(c.size);
  CHECK(*c.size < runs.size() / 10);
}

TEST_CASE("igzip in parts gives the same bytes for the same input and parts, on any thread",
          "[image][deflate][determinism]") {
  const std::vector<std::uint8_t> in = generated_bytes(700'000, Kind::Ramp, 11);
  const Compressed first = in_parts(in, 65'536);
  REQUIRE(first.size);
  CHECK(in_parts(in, 65'536).bytes == first.bytes);
  // After a stream of other bytes and other parts on the same thread's stream state.
  REQUIRE(in_parts(generated_bytes(90'000, Kind::Noise, 3), 1000).size);
  CHECK(in_parts(in, 65'536).bytes == first.bytes);
  Compressed on_thread;
  std::thread([&] { on_thread = in_parts(in, 65'536); }).join();
  CHECK(on_thread.bytes == first.bytes);
}

TEST_CASE("igzip in parts reports a stream that outgrew its room", "[image][deflate]") {
  const std::vector<std::uint8_t> noise = generated_bytes(200'000, Kind::Noise, 9);
  for (const std::size_t room :
       {std::size_t{0}, std::size_t{64}, std::size_t{100'000}, std::size_t{199'999}}) {
    CAPTURE(room);
    CHECK_FALSE(in_parts(noise, 65'536, room).size);
  }
  // The same stream with room enough, after the failures on the same thread.
  const Compressed c = in_parts(noise, 65'536);
  REQUIRE(c.size);
  CHECK(inflated(c.bytes, noise.size()) == noise);
}

TEST_CASE("igzip in parts refuses parts that do not add up to the total", "[image][deflate]") {
  LargeBuffer out;
  const auto none = [](std::span<std::uint8_t>) { return std::size_t{0}; };
  CHECK_THROWS_AS(image::detail::zlib_fast_parts(10, 4, none, 1024, out), PreconditionError);
  const auto too_long = [](std::span<std::uint8_t> part) { return part.size() + 1; };
  CHECK_THROWS_AS(image::detail::zlib_fast_parts(10, 4, too_long, 1024, out), PreconditionError);
  CHECK_THROWS_AS(image::detail::zlib_fast_parts(10, 0, none, 1024, out), PreconditionError);
}
