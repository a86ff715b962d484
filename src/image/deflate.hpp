#pragma once
// The two zlib-stream compressors behind the PNG encoder (internal to the image library).

#include <cstddef>
#include <cstdint>
#include <span>

#include "vochart/image/large_buffer.hpp"

namespace vochart::image::detail {

/// ISA-L igzip, level 2, one stateless call: about 1.5 ms for the 5.8 MB of rows of a 1600 × 1200
/// frame. Its bytes are the same on every x86-64 CPU with SSE4.2 (docs/png-encoding.md).
/// Writes the stream to `out` (grown as needed) and returns its size.
std::size_t zlib_fast(std::span<const std::uint8_t> in, LargeBuffer& out);

/// libdeflate at `level` (1 to 12): smaller streams, many times slower.
std::size_t zlib_small(std::span<const std::uint8_t> in, int level, LargeBuffer& out);

}  // namespace vochart::image::detail
