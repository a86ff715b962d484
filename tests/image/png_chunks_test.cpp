#include "vochart/image/png_chunks.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <string>

#include "support/png_decode.hpp"
#include "vochart/core/check.hpp"
#include "vochart/image/png_encoder.hpp"

using namespace vochart;
using namespace std::string_view_literals;

TEST_CASE("the CRC is the CRC-32 of ISO 3309 on the standard check values", "[image][crc]") {
  CHECK(image::crc32("") == 0x00000000u);
  CHECK(image::crc32("123456789") == 0xCBF43926u);
  CHECK(image::crc32("The quick brown fox jumps over the lazy dog") == 0x414FA339u);
  CHECK(image::crc32(std::string(32, '\0')) == 0x190A55ADu);
  CHECK(image::crc32(std::string(32, '\xFF')) == 0xFF6CAB0Bu);
}

TEST_CASE("the CRC agrees with zlib's on random data of every length and can be continued",
          "[image][crc]") {
  std::mt19937 rng(7);
  for (std::size_t length : {1u, 3u, 15u, 16u, 17u, 63u, 64u, 255u, 1000u, 4096u, 100003u}) {
    std::string bytes(length, '\0');
    for (char& c : bytes) c = static_cast<char>(rng());
    INFO(length);
    CHECK(image::crc32(bytes) == test::zlib_crc32(bytes));
    const std::size_t cut = length / 3;
    CHECK(image::crc32(std::string_view(bytes).substr(cut),
                       image::crc32(std::string_view(bytes).substr(0, cut))) ==
          image::crc32(bytes));
  }
}

TEST_CASE("integers are written big-endian", "[image][png]") {
  std::string out;
  image::put_be32(out, 0x01020304u);
  image::put_be16(out, 0xA0B0u);
  image::put_be32(out, 0xFFFFFFFFu);
  CHECK(out == std::string("\x01\x02\x03\x04\xA0\xB0\xFF\xFF\xFF\xFF", 10));
}

TEST_CASE("a chunk is length, type, data and the CRC of type and data", "[image][png]") {
  std::string iend;
  image::append_png_chunk(iend, "IEND", "");
  // Every PNG ends with these twelve bytes.
  CHECK(iend == std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12));

  std::string out = "prefix";
  image::append_png_chunk(out, "tEXt", "Software\0vochart"sv);
  const auto chunks = test::png_chunks(std::string(image::kPngSignature) + out.substr(6));
  REQUIRE(chunks.size() == 1);
  CHECK(chunks[0].type == "tEXt");
  CHECK(chunks[0].data == "Software\0vochart"sv);
  CHECK(out.starts_with("prefix"));

  CHECK_THROWS_AS(image::append_png_chunk(out, "IDA", "x"), PreconditionError);
  CHECK_THROWS_AS(image::append_png_chunk(out, "IDATA", "x"), PreconditionError);
}

TEST_CASE("the header describes an 8-bit RGB image of the size asked for", "[image][png]") {
  const std::string ihdr = image::png_ihdr(1600, 1200);
  CHECK(ihdr == std::string("\0\0\x06\x40\0\0\x04\xB0\x08\x02\0\0\0", 13));
  CHECK_THROWS_AS(image::png_ihdr(0, 10), PreconditionError);
  CHECK_THROWS_AS(image::png_ihdr(10, -1), PreconditionError);
}

TEST_CASE("pHYs holds the resolution as pixels per metre on both axes, unit metre",
          "[image][png]") {
  const std::string phys = image::png_phys(300.0);
  REQUIRE(phys.size() == 9);
  CHECK(test::be32(phys, 0) == 11811);
  CHECK(test::be32(phys, 4) == 11811);
  CHECK(phys[8] == 1);
  CHECK(test::be32(image::png_phys(127.0), 0) == 5000);
  CHECK_THROWS_AS(image::png_phys(0.0), PreconditionError);
  CHECK_THROWS_AS(image::png_phys(-72.0), PreconditionError);
  // An encoded image carries it between IHDR and IDAT, where PNG wants it.
  image::Raster r;
  r.resize(3, 2);
  r.fill({1, 2, 3});
  const auto chunks = test::png_chunks(image::encode_png(r, image::PngCompression::Fast, 96.0));
  REQUIRE(chunks.size() == 4);
  CHECK(chunks[1].type == "pHYs");
  CHECK(test::be32(chunks[1].data, 0) == 3780);
}
