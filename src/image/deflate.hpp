#pragma once
// The two zlib-stream compressors behind the PNG encoder (internal to the image library).

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include "vochart/image/large_buffer.hpp"

namespace vochart::image::detail {

/// ISA-L igzip, level 2, one stateless call: about 1.5 ms for the 5.8 MB of rows of a 1600 × 1200
/// frame. Its bytes are the same on every x86-64 CPU with SSE4.2 (docs/png-encoding.md).
/// Writes the stream to `out` (grown as needed) and returns its size.
std::size_t zlib_fast(std::span<const std::uint8_t> in, LargeBuffer& out);

/// The same compressor over input that arrives in parts, for input that need not exist whole:
/// `next(part)` writes the next bytes to the front of `part` (at most its size, at least one byte
/// while any are left) and returns how many. `total` is the size of all of them, and `room_bytes`
/// the output that may be written. The bytes depend on the input and the sizes of the parts only.
/// Returns the stream's size in `out`, or nothing when it needed more than `room_bytes` (then
/// compress the whole input with zlib_fast, which falls back to stored blocks).
std::optional<std::size_t> zlib_fast_parts(
    std::size_t total, std::size_t part_bytes,
    const std::function<std::size_t(std::span<std::uint8_t>)>& next, std::size_t room_bytes,
    LargeBuffer& out);

/// The output room zlib_fast takes for `in_bytes` of input (a function of the size alone).
std::size_t zlib_fast_room(std::size_t in_bytes);

/// libdeflate at `level` (1 to 12): smaller streams, many times slower.
std::size_t zlib_small(std::span<const std::uint8_t> in, int level, LargeBuffer& out);

}  // namespace vochart::image::detail
