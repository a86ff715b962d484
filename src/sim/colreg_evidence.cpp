#include "colreg_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vochart::colreg_detail {

std::string number_text(double x, int decimals) {
  char buffer[64];
  const double r = std::round(x * std::pow(10.0, decimals)) / std::pow(10.0, decimals);
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, r == 0.0 ? 0.0 : r);
  return buffer;
}

double unit_score(double x) { return std::isfinite(x) ? std::clamp(x, 0.0, 1.0) : 0.0; }

}  // namespace vochart::colreg_detail
