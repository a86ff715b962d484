#include "vochart/core/statistics.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

using namespace vochart;

TEST_CASE("the Wilson interval matches Newcombe's published score intervals", "[sweep][stats]") {
  // Newcombe (1998), Statistics in Medicine 17:857-872, Table I, method 3 (score, no
  // continuity correction), to the four decimals printed there.
  struct Case {
    std::size_t k, n;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    INFO(c.k << "/" << c.n);
    const ProportionInterval w = wilson_interval(c.k, c.n);
    CHECK(w.low == Approx(c.low).margin(5e-5));
    CHECK(w.high == Approx(c.high).margin(5e-5));
  }
}

TEST_CASE("the Wilson interval holds the rate, stays within 0 to 1 and narrows with more runs",
          "[sweep][stats]") {
  double previous_width = 2.0;
  for (std::size_t n : {1u, 2u, 7u, 50u, 1000u, 100000u}) {
    for (std::size_t k = 0; k <= n; k += std::max<std::size_t>(1, n / 13)) {
      const ProportionInterval w = wilson_interval(k, n);
      const double p = static_cast<double>(k) / static_cast<double>(n);
      CHECK(w.low >= 0.0);
      CHECK(w.high <= 1.0);
      CHECK(w.low <= p);
      CHECK(w.high >= p);
      CHECK(w.high > w.low);  // never empty, even at p = 0 or 1
      if (k == 0) CHECK(w.low == 0.0);
      if (k == n) CHECK(w.high == 1.0);
    }
  }
  for (std::size_t n : {2u, 8u, 50u, 1000u, 100000u}) {
    const ProportionInterval half = wilson_interval(n / 2, n);
    CHECK(half.high - half.low < previous_width);
    previous_width = half.high - half.low;
  }
  CHECK(wilson_interval(0, 0).low == 0.0);
  CHECK(wilson_interval(0, 0).high == 1.0);
}

// The type-7 quantile by its definition, from an unsorted sample: the value below which
// h = (n − 1)·q order statistics lie, interpolated, found by a brute-force count.
double brute_quantile(std::vector<double> v, double q) {
  const double h = static_cast<double>(v.size() - 1) * q;
  const auto k = static_cast<std::size_t>(std::floor(h));
  auto order_statistic = [&](std::size_t j) {
    for (double x : v) {
      std::size_t below = 0, equal = 0;
      for (double y : v) {
        below += y < x ? 1 : 0;
        equal += y == x ? 1 : 0;
      }
      if (below <= j && j < below + equal) return x;
    }
    return std::nan("");
  };
  const double lo = order_statistic(k), hi = order_statistic(std::min(k + 1, v.size() - 1));
  return lo + (h - static_cast<double>(k)) * (hi - lo);
}

TEST_CASE("quantiles agree with a brute-force count of order statistics", "[sweep][stats]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> value(0.5, 3.0);
  for (std::size_t n : {1u, 2u, 3u, 10u, 57u, 200u}) {
    std::vector<double> v(n);
    for (double& x : v) x = value(rng);
    if (n > 5) v[3] = v[4];  // ties
    std::vector<double> sorted = v;
    std::sort(sorted.begin(), sorted.end());
    for (double q : {0.0, 0.05, 0.25, 0.5, 0.9, 1.0}) {
      INFO("n " << n << " q " << q);
      CHECK(quantile_sorted(sorted, q) == Approx(brute_quantile(v, q)).epsilon(1e-12));
    }
  }
}

TEST_CASE("quantiles: R's and NumPy's default on a small sample, and no sample", "[sweep][stats]") {
  const std::vector<double> v{1, 2, 3, 4, 10};  // R: quantile(c(1,2,3,4,10), c(.05,.5,.9))
  CHECK(quantile_sorted(v, 0.05) == Approx(1.2));
  CHECK(quantile_sorted(v, 0.5) == 3.0);
  CHECK(quantile_sorted(v, 0.9) == Approx(7.6));
  CHECK(quantile_sorted(v, 0.0) == 1.0);
  CHECK(quantile_sorted(v, 1.0) == 10.0);
  CHECK(std::isnan(quantile_sorted(std::vector<double>{}, 0.5)));
}
