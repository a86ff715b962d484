#include "vochart/image/png_chunks.hpp"

#include <isa-l/crc.h>

#include <cmath>

#include "vochart/core/check.hpp"

namespace vochart::image {

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  // ISA-L's reflected CRC-32 is zlib's crc32() (folded with PCLMULQDQ where the CPU has it; the
  // value is the same on every CPU, only the speed differs).
  return crc32_gzip_refl(crc, reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
}

void put_be32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xFF));
}

void put_be16(std::string& out, std::uint16_t v) {
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v & 0xFF));
}

void append_png_chunk(std::string& out, std::string_view type, std::string_view data) {
  VOCHART_CHECK(type.size() == 4,
                "a PNG chunk type has four letters, got '" + std::string(type) + "'");
  VOCHART_CHECK(data.size() < (std::uint32_t{1} << 31),
                "a PNG chunk holds less than 2 GiB, got " + std::to_string(data.size()) + " bytes");
  put_be32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type);
  out.append(data);
  put_be32(out, crc32(std::string_view(out).substr(start)));
}

std::string png_ihdr(int width_px, int height_px) {
  VOCHART_CHECK(width_px >= 1 && height_px >= 1, "a PNG is at least 1 x 1 px, got " +
                                                     std::to_string(width_px) + " x " +
                                                     std::to_string(height_px));
  std::string ihdr;
  put_be32(ihdr, static_cast<std::uint32_t>(width_px));
  put_be32(ihdr, static_cast<std::uint32_t>(height_px));
  ihdr.push_back(8);     // bit depth
  ihdr.push_back(2);     // colour type: RGB
  ihdr.append(3, '\0');  // compression (deflate), filter method 0, no interlace
  return ihdr;
}

std::string png_phys(double dpi) {
  const double per_metre = std::round(dpi / 0.0254);
  VOCHART_CHECK(dpi > 0.0 && per_metre >= 1.0 && per_metre <= 4294967295.0,
                "a PNG resolution must be positive and fit 32 bits, got " + std::to_string(dpi));
  std::string phys;
  put_be32(phys, static_cast<std::uint32_t>(per_metre));
  put_be32(phys, static_cast<std::uint32_t>(per_metre));
  phys.push_back(1);  // unit: metre
  return phys;
}

}  // namespace vochart::image
