#include "fixed_decimals.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>

using vochart::io::append_fixed;
using vochart::io::rounded;

namespace {

std::string fast(double x, int decimals) {
  fmt::memory_buffer out;
  append_fixed(out, x, decimals);
  return fmt::to_string(out);
}

// What the trajectory file wrote before, and what a reader of it relies on.
std::string reference(double x, int decimals) {
  return fmt::format("{:.{}f}", rounded(x, decimals), decimals);
}

}  // namespace

TEST_CASE("fixed decimals read as fmt writes the rounded number, at every magnitude",
          "[io][csv][oracle]") {
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 17);
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (int k = 0; k < 20000; ++k) {
      const double x = mantissa(rng) * std::pow(10.0, exponent(rng));
      REQUIRE(fast(x, decimals) == reference(x, decimals));
    }
  }
}

TEST_CASE("fixed decimals agree on halves, signs, zeros and values that are not numbers",
          "[io][csv][oracle]") {
  const double inf = std::numeric_limits<double>::infinity();
  const double cases[] = {0.0,          -0.0,
                          0.5,          -0.5,
                          1.5,          2.5,
                          0.0005,       -0.0005,
                          0.00049,      -0.00049,
                          1.0005,       -1.0005,
                          359.99995,    0.125,
                          -0.125,       1e11,
                          -1e11,        99999999999.9995,
                          1e14,         -1e14,
                          1e20,         -1e300,
                          5e-324,       -5e-324,
                          inf,          -inf,
                          std::nan(""), 12345.678949999,
                          -11112.0,     180.10795};
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (double x : cases) {
      INFO(x << " at " << decimals << " decimals");
      CHECK(fast(x, decimals) == reference(x, decimals));
    }
  }
  // Numbers on either side of each rounding boundary of 3 decimals, one double apart.
  for (double boundary = -20.0; boundary <= 20.0; boundary += 0.0005) {
    for (double x : {std::nextafter(boundary, -inf), boundary, std::nextafter(boundary, inf)}) {
      REQUIRE(fast(x, 3) == reference(x, 3));
    }
  }
}

TEST_CASE("fixed decimals beyond the table fall back to fmt", "[io][csv]") {
  CHECK(fast(1.0 / 3.0, 12) == reference(1.0 / 3.0, 12));
  CHECK(fast(2.0, 0) == "2");
  CHECK(fast(-2.25, 1) == "-2.3");     // a half goes away from zero, as rounded() rounds
  CHECK(fast(-0.0004, 3) == "0.000");  // no negative zero
}
