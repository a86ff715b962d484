#include "deflate.hpp"

#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "vochart/core/check.hpp"

namespace vochart::image::detail {

namespace {

constexpr std::uint32_t kIgzipLevel = 2;

struct CompressorDeleter {
  void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
};

constexpr std::size_t kMaxInput = std::size_t{1} << 31;  // igzip counts in 32 bits

// A zeroed stream of level 2 writing a zlib stream to `room`. Zeroed first:
// isal_deflate_stateless_init leaves hist_bits (the window) and parts of the internal state as
// they were, so stack garbage chose the window, and the bytes (an ASan build gave 96 KB instead
// of 68 KB for the same rows). hist_bits 0 is the full 32 KiB window.
void set_up(isal_zstream& stream, bool stateless, std::span<std::uint8_t> room) {
  thread_local std::vector<std::uint8_t> level_buffer(ISAL_DEF_LVL2_DEFAULT);
  stream = isal_zstream{};
  if (stateless) {
    isal_deflate_stateless_init(&stream);
  } else {
    isal_deflate_init(&stream);
  }
  stream.hist_bits = 0;
  stream.level = kIgzipLevel;
  stream.level_buf = level_buffer.data();
  stream.level_buf_size = static_cast<std::uint32_t>(level_buffer.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.flush = NO_FLUSH;
  stream.next_out = room.data();
  stream.avail_out = static_cast<std::uint32_t>(room.size());
}

}  // namespace

std::size_t zlib_fast_room(std::size_t in_bytes) { return in_bytes + in_bytes / 8 + 1024; }

std::size_t zlib_fast(std::span<const std::uint8_t> in, LargeBuffer& out) {
  VOCHART_CHECK(in.size() < kMaxInput,
                "igzip compresses less than 2 GiB at once, got " + std::to_string(in.size()));
  // The output bound depends on the input size only: a stateless call whose output did not fit
  // would fall back to stored blocks, and the bytes must not depend on anything but the input.
  const std::span<std::uint8_t> room = out.resize(zlib_fast_room(in.size()));
  isal_zstream stream;
  set_up(stream, true, room);
  stream.end_of_stream = 1;
  stream.next_in = const_cast<std::uint8_t*>(in.data());  // igzip does not write its input
  stream.avail_in = static_cast<std::uint32_t>(in.size());
  const int status = isal_deflate_stateless(&stream);
  VOCHART_CHECK(status == COMP_OK, "igzip failed with status " + std::to_string(status));
  return stream.total_out;
}

std::optional<std::size_t> zlib_fast_parts(
    std::size_t total, std::size_t part_bytes,
    const std::function<std::size_t(std::span<std::uint8_t>)>& next, std::size_t room_bytes,
    LargeBuffer& out) {
  VOCHART_CHECK(total < kMaxInput && room_bytes < kMaxInput && part_bytes >= 1,
                "igzip compresses less than 2 GiB at once, got " + std::to_string(total));
  // The stream keeps a window and buffers of about 200 KB: one per thread, made once.
  thread_local const std::unique_ptr<isal_zstream> stream = std::make_unique<isal_zstream>();
  thread_local std::vector<std::uint8_t> part;
  part.resize(std::min(part_bytes, std::max<std::size_t>(total, 1)));
  set_up(*stream, false, out.resize(room_bytes));
  std::size_t given = 0;
  do {
    const std::size_t n = total > given ? next(part) : 0;
    VOCHART_CHECK((n >= 1 || given == total) && n <= part.size() && n <= total - given,
                  "a part of " + std::to_string(n) + " bytes after " + std::to_string(given) +
                      " of " + std::to_string(total));
    given += n;
    stream->end_of_stream = given == total ? 1 : 0;
    stream->next_in = part.data();
    stream->avail_in = static_cast<std::uint32_t>(n);
    // igzip takes the whole part (keeping what it cannot code yet) unless the room runs out.
    for (int idle = 0;;) {
      const std::uint32_t in_before = stream->avail_in, out_before = stream->avail_out;
      const int status = isal_deflate(stream.get());
      VOCHART_CHECK(status == COMP_OK, "igzip failed with status " + std::to_string(status));
      if (given == total ? stream->internal_state.state == ZSTATE_END : stream->avail_in == 0)
        break;
      if (stream->avail_out == 0) return std::nullopt;
      const bool moved = stream->avail_in != in_before || stream->avail_out != out_before;
      idle = moved ? 0 : idle + 1;
      VOCHART_CHECK(idle < 16, "igzip made no progress");
    }
  } while (given < total);
  return stream->total_out;
}

std::size_t zlib_small(std::span<const std::uint8_t> in, int level, LargeBuffer& out) {
  const std::unique_ptr<libdeflate_compressor, CompressorDeleter> compressor(
      libdeflate_alloc_compressor(level));
  VOCHART_CHECK(compressor != nullptr,
                "libdeflate cannot make a compressor of level " + std::to_string(level));
  const std::span<std::uint8_t> room =
      out.resize(libdeflate_zlib_compress_bound(compressor.get(), in.size()));
  const std::size_t size =
      libdeflate_zlib_compress(compressor.get(), in.data(), in.size(), room.data(), room.size());
  VOCHART_CHECK(size > 0, "libdeflate: the bound it gave was too small");
  return size;
}

}  // namespace vochart::image::detail
