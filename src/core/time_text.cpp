#include "vochart/core/time_text.hpp"

#include <cmath>
#include <cstdio>

namespace vochart {

namespace {

constexpr const char* kMinus = "\xE2\x88\x92";  // U+2212, the typographic minus

// Both forms from one rounding, so that the compact text is the full text minus its bracket.
std::string written(double t_s, bool with_seconds) {
  if (!std::isfinite(t_s)) return "–";
  const double magnitude_s = std::fabs(t_s);
  char buffer[96];
  // Beyond any run (and beyond exact integers in a double): no clock, just seconds.
  if (magnitude_s >= 1e12) {
    std::snprintf(buffer, sizeof buffer, "%s%.3g s", t_s < 0 ? kMinus : "", magnitude_s);
    return buffer;
  }
  const long long tenths = std::llround(magnitude_s * 10.0);
  const long long whole = std::llround(magnitude_s);
  const char* sign = whole == 0 && tenths == 0 ? "" : t_s < 0 ? kMinus : "";
  if (tenths < 100 && tenths % 10 != 0) {
    std::snprintf(buffer, sizeof buffer, "%s%lld.%lld s", sign, tenths / 10, tenths % 10);
  } else if (whole < 60) {
    std::snprintf(buffer, sizeof buffer, "%s%lld s", sign, whole);
  } else {
    const long long h = whole / 3600, min = whole / 60 % 60, s = whole % 60;
    const int n = h > 0 ? std::snprintf(buffer, sizeof buffer, "%s%lld h %02lld min %02lld s", sign,
                                        h, min, s)
                        : std::snprintf(buffer, sizeof buffer, "%s%lld min %02lld s", sign, min, s);
    if (with_seconds && n > 0)
      std::snprintf(buffer + n, sizeof buffer - static_cast<std::size_t>(n), " (%s%lld s)", sign,
                    whole);
  }
  return buffer;
}

}  // namespace

std::string time_text(double t_s) { return written(t_s, true); }

std::string compact_time_text(double t_s) { return written(t_s, false); }

}  // namespace vochart
