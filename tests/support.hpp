// Helpers shared by the test suites.
#pragma once

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/error.hpp"

namespace castel::test {

/// The message of the castel::Error that f() throws, or "no castel::Error" if none.
template <class F>
std::string error_message(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no castel::Error";
}

using castel::distance_to_segment;  // vec.hpp

/// A random Bézier curve whose poles lie in a box of random size 10^[-2, 3] around a random
/// centre up to twice that size away, so that the control polygon's size is not always the
/// box's; weights log-uniform in [1/4, 4] when rational (so never all equal).
template <int D>
Bezier<D> random_scaled_bezier(std::mt19937& rng, int degree, bool rational) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-2.0, 3.0);
  std::uniform_real_distribution<double> log_w(std::log(0.25), std::log(4.0));
  const double size = std::pow(10.0, exponent(rng));
  Vec<D> centre;
  for (int k = 0; k < D; ++k) centre[k] = 2 * size * unit(rng);
  std::vector<Vec<D>> poles(static_cast<std::size_t>(degree) + 1);
  for (auto& p : poles)
    for (int k = 0; k < D; ++k) p[k] = centre[k] + size * unit(rng);
  std::vector<double> weights;
  if (rational)
    for (int i = 0; i <= degree; ++i) weights.push_back(std::exp(log_w(rng)));
  return Bezier<D>(std::move(poles), std::move(weights));
}

/// The largest |coordinate| of a curve's poles.
template <class Curve>
double pole_size(const Curve& c) {
  double m = 0;
  for (const auto& p : c.poles()) m = std::max(m, max_abs(p));
  return m;
}

/// The largest weight over the smallest (1 for a polynomial curve).
inline double weight_ratio(const std::vector<double>& w) {
  if (w.empty()) return 1.0;
  const auto [lo, hi] = std::minmax_element(w.begin(), w.end());
  return *hi / *lo;
}

}  // namespace castel::test
