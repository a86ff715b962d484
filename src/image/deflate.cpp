#include "deflate.hpp"

#include <isa-l/igzip_lib.h>
#include <libdeflate.h>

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

}  // namespace

std::size_t zlib_fast(std::span<const std::uint8_t> in, LargeBuffer& out) {
  VOCHART_CHECK(in.size() < (std::size_t{1} << 31),
                "igzip compresses less than 2 GiB at once, got " + std::to_string(in.size()));
  // The output bound depends on the input size only: a stateless call whose output did not fit
  // would fall back to stored blocks, and the bytes must not depend on anything but the input.
  const std::span<std::uint8_t> room = out.resize(in.size() + in.size() / 8 + 1024);
  thread_local std::vector<std::uint8_t> level_buffer(ISAL_DEF_LVL2_DEFAULT);
  // Zeroed first: isal_deflate_stateless_init leaves hist_bits (the window) and parts of the
  // internal state as they were, so stack garbage chose the window, and the bytes (an ASan build
  // gave 96 KB instead of 68 KB for the same rows). hist_bits 0 is the full 32 KiB window.
  isal_zstream stream{};
  isal_deflate_stateless_init(&stream);
  stream.hist_bits = 0;
  stream.level = kIgzipLevel;
  stream.level_buf = level_buffer.data();
  stream.level_buf_size = static_cast<std::uint32_t>(level_buffer.size());
  stream.gzip_flag = IGZIP_ZLIB;
  stream.end_of_stream = 1;
  stream.flush = NO_FLUSH;
  stream.next_in = const_cast<std::uint8_t*>(in.data());  // igzip does not write its input
  stream.avail_in = static_cast<std::uint32_t>(in.size());
  stream.next_out = room.data();
  stream.avail_out = static_cast<std::uint32_t>(room.size());
  const int status = isal_deflate_stateless(&stream);
  VOCHART_CHECK(status == COMP_OK, "igzip failed with status " + std::to_string(status));
  return stream.total_out;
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
