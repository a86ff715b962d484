#pragma once
// The pieces of a PNG file (PNG specification, 3rd edition, 5.2–5.3): the signature,
// big-endian integers, and chunks with their CRC. The still and the animated PNG writers are
// built from them.

#include <cstdint>
#include <string>
#include <string_view>

namespace vochart::image {

inline constexpr std::string_view kPngSignature{"\x89PNG\r\n\x1a\n", 8};

/// CRC-32 (ISO 3309, the one PNG and zlib use) of `bytes`, continuing from `crc`.
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

/// Appends `v` to `out` in network byte order, as every PNG integer is written.
void put_be32(std::string& out, std::uint32_t v);
void put_be16(std::string& out, std::uint16_t v);

/// Appends one chunk to `out`: the data's length, the four-letter type, the data, and the CRC of
/// type and data. PreconditionError for a type that is not four letters.
void append_png_chunk(std::string& out, std::string_view type, std::string_view data);

/// The 13 data bytes of the IHDR chunk of an 8-bit RGB, non-interlaced image of that size.
/// PreconditionError unless both sides are 1 to 2^31 − 1.
std::string png_ihdr(int width_px, int height_px);

/// The 9 data bytes of a pHYs chunk (PNG 11.3.5.3): `dpi` as pixels per metre, both axes, unit
/// metre. PreconditionError unless dpi is positive and the count fits 32 bits.
std::string png_phys(double dpi);

}  // namespace vochart::image
