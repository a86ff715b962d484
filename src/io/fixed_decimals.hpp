#pragma once
// A number rounded to fixed decimals and written as text, exactly as
// fmt::format("{:.{}f}", rounded(x, decimals), decimals) writes it, several times faster: the
// trajectory file holds some 40 numbers per row and 4500 rows per 75-minute run. Private to io/.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <iterator>

#include "json_numbers.hpp"

namespace vochart::io {

/// Appends x rounded to `decimals` places (0 to 9) to `out`.
inline void append_fixed(fmt::memory_buffer& out, double x, int decimals) {
  static constexpr std::int64_t kPowers[] = {1,      10,      100,      1000,      10000,
                                             100000, 1000000, 10000000, 100000000, 1000000000};
  // rounded() is round(x·10^d) / 10^d. Below 10^14 the integer n = round(x·10^d) is exact, and
  // the double nearest n / 10^d lies within a fiftieth of a unit of the last decimal from it, so
  // it prints at d decimals as n with the point put in. Beyond that, and for NaN and infinities,
  // fmt does it.
  const bool tabled = decimals >= 0 && decimals <= 9;
  // The powers of ten up to 10^9 are exact doubles: the same as rounded()'s std::pow.
  const double scaled = tabled ? std::round(x * static_cast<double>(kPowers[decimals])) : 0.0;
  if (!tabled || !(std::abs(scaled) < 1e14)) {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", rounded(x, decimals), decimals);
    return;
  }
  auto n = static_cast<std::int64_t>(scaled);
  if (n < 0) {
    out.push_back('-');
    n = -n;
  }
  const std::int64_t unit = kPowers[decimals];
  const fmt::format_int whole(n / unit);
  out.append(whole.data(), whole.data() + whole.size());
  if (decimals == 0) return;
  out.push_back('.');
  char digits[9];
  std::int64_t fraction = n % unit;
  for (int i = decimals - 1; i >= 0; --i) {
    digits[i] = static_cast<char>('0' + fraction % 10);
    fraction /= 10;
  }
  out.append(digits, digits + decimals);
}

}  // namespace vochart::io
