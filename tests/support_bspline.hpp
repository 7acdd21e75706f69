// Helpers of the B-spline suites: random B-splines with their poles and weights, random
// points, curve differences, interpolation and derivative-jump checks.
#pragma once

#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

#include "castel/bspline.hpp"

namespace castel::test {

/// Where random_poles puts poles: a box of half-width size = 10^e, e uniform in
/// [min_exponent, max_exponent], around a centre whose coordinates are uniform in
/// [-centre_offset size, centre_offset size], so that the control polygon's size and its
/// distance from the origin are not always the same. The defaults are those of
/// random_scaled_bezier (support.hpp).
struct RandomPoles {
  double min_exponent = -2, max_exponent = 3;
  double centre_offset = 2;
};

/// Weights log-uniform in [min, max] (when min * max = 1, 1/w is drawn like w).
struct RandomWeights {
  double min = 0.25, max = 4;
};

/// `count` poles in one box drawn as `box` says.
template <int D>
std::vector<Vec<D>> random_poles(std::mt19937& rng, std::size_t count, const RandomPoles& box = {}) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(box.min_exponent, box.max_exponent);
  const double size = std::pow(10.0, exponent(rng));
  Vec<D> centre;
  for (int k = 0; k < D; ++k) centre[k] = box.centre_offset * size * unit(rng);
  std::vector<Vec<D>> poles(count);
  for (auto& p : poles)
    for (int k = 0; k < D; ++k) p[k] = centre[k] + size * unit(rng);
  return poles;
}

/// `count` weights drawn as `range` says.
inline std::vector<double> random_weights(std::mt19937& rng, std::size_t count,
                                          const RandomWeights& range = {}) {
  std::uniform_real_distribution<double> log_w(std::log(range.min), std::log(range.max));
  std::vector<double> w(count);
  for (auto& x : w) x = std::exp(log_w(rng));
  return w;
}

/// What random_bspline draws. Knot gaps are scale * [1/4, 1], with one scale per curve, from
/// a first knot within 2 scales of 0:
/// - decimal: scale 10^[-1, 1], gaps and first knot with full mantissas;
/// - dyadic: scale 2^(-3 .. 3), gaps multiples of scale / 64, first knot a multiple of
///   scale / 4. Every knot is then a multiple of 2^-9 (and, for the spans here, below 2^10),
///   so every sum and difference of knots is exact: the exact rationals of CGAL's references
///   stay short (their denominators multiply up to p^2 / 2 knot differences), and a periodic
///   curve's knot intervals repeat exactly;
/// - dyadic_above_degree_10: dyadic for degree > 10, decimal below.
/// A periodic curve (stored unwrapped, its first `degree` poles and weights repeated at the
/// end) has degree + s distinct poles and the knot gaps of one period repeated; with decimal
/// knots the repeated gaps are summed with rounding, so its knot intervals repeat to about
/// an ulp of the knots (which BSpline accepts), not exactly. Otherwise the domain holds s
/// non-empty spans, whose s - 1 interior knots have multiplicity 1 .. degree uniformly, or,
/// when `breaks`, one time in 8 degree + 1 (a break, which OCCT refuses); s is uniform in
/// [min_spans, max_spans]. Poles and weights as `poles` and `weights` say.
struct RandomBSpline {
  enum class Ends { clamped, unclamped, either };  // either: a fair coin per curve
  enum class Knots { decimal, dyadic, dyadic_above_degree_10 };
  bool rational = false;
  bool periodic = false;
  Ends ends = Ends::either;  // not periodic
  Knots knots = Knots::decimal;
  bool breaks = false;       // not periodic
  int min_spans = 1, max_spans = 4;
  RandomPoles poles;
  RandomWeights weights;
};

/// A random B-spline of degree p drawn as `options` say.
template <int D>
BSpline<D> random_bspline(std::mt19937& rng, int p, const RandomBSpline& options) {
  using Knots = RandomBSpline::Knots;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto P = static_cast<std::size_t>(p);
  const bool dyadic = options.knots == Knots::dyadic ||
                      (options.knots == Knots::dyadic_above_degree_10 && p > 10);
  const double scale = dyadic ? std::ldexp(1.0, static_cast<int>(rng() % 7) - 3)
                              : std::pow(10.0, 2 * unit(rng) - 1);
  const auto gap = [&] {
    return dyadic ? scale * static_cast<double>(16 + rng() % 49) / 64
                  : scale * (0.25 + 0.75 * unit(rng));
  };
  std::vector<double> knots{dyadic ? scale * (static_cast<double>(rng() % 17) - 8) / 4
                                   : scale * (4 * unit(rng) - 2)};
  std::uniform_int_distribution<int> spans_of(options.min_spans, options.max_spans);
  const auto spans = static_cast<std::size_t>(spans_of(rng));
  std::size_t distinct = P + spans;  // poles, the periodic repeat aside
  if (options.periodic) {
    std::vector<double> gaps(distinct);  // one period's knot intervals
    for (auto& g : gaps) g = gap();
    while (knots.size() < distinct + 2 * P + 1)
      knots.push_back(knots.back() + gaps[(knots.size() - 1) % distinct]);
  } else {
    const bool clamped = options.ends == RandomBSpline::Ends::either
                             ? rng() % 2 == 0
                             : options.ends == RandomBSpline::Ends::clamped;
    for (std::size_t i = 0; i < P; ++i) knots.push_back(clamped ? knots.back() : knots.back() + gap());
    for (std::size_t k = 1; k < spans; ++k) {
      const double u = knots.back() + gap();
      std::size_t mult = 1 + rng() % P;
      if (options.breaks && rng() % 8 == 0) mult = P + 1;
      knots.insert(knots.end(), mult, u);
    }
    knots.push_back(knots.back() + gap());
    for (std::size_t i = 0; i < P; ++i) knots.push_back(clamped ? knots.back() : knots.back() + gap());
    distinct = knots.size() - P - 1;
  }
  std::vector<Vec<D>> poles = random_poles<D>(rng, distinct, options.poles);
  std::vector<double> w = options.rational ? random_weights(rng, distinct, options.weights)
                                           : std::vector<double>{};
  for (std::size_t i = 0; options.periodic && i < P; ++i) {
    poles.push_back(poles[i]);
    if (options.rational) w.push_back(w[i]);
  }
  return BSpline<D>(p, std::move(knots), std::move(poles), std::move(w), options.periodic);
}

// n points uniform in the box [-range, range]^D.
template <int D>
std::vector<Vec<D>> random_points(std::mt19937& rng, std::size_t n, double range = 10.0) {
  std::uniform_real_distribution<double> u(-range, range);
  std::vector<Vec<D>> p(n);
  for (auto& v : p)
    for (std::size_t j = 0; j < static_cast<std::size_t>(D); ++j) v[j] = u(rng);
  return p;
}

// Largest |a(t) - b(t)| over `samples` parameters spread over a's domain, ends included,
// derivatives 0 .. k.
template <int D>
double max_difference(const BSpline<D>& a, const BSpline<D>& b, int k, int samples = 400) {
  const Domain dom = a.domain();
  double worst = 0;
  for (int s = 0; s <= samples; ++s) {
    const double t = dom.first + dom.length() * s / samples;
    const auto da = a.derivatives(t, k), db = b.derivatives(t, k);
    for (std::size_t j = 0; j <= static_cast<std::size_t>(k); ++j)
      worst = std::fmax(worst, castel::max_abs(da[j] - db[j]));
  }
  return worst;
}

// C(params[i]) = points[i] from each side that exists.
template <int D>
void check_interpolates(const BSpline<D>& c, const std::vector<Vec<D>>& points,
                        const std::vector<double>& params, double tol = 1e-13) {
  for (std::size_t i = 0; i < points.size(); ++i)
    for (Side side : {Side::left, Side::right}) {
      BOOST_TEST_CONTEXT("point " << i) {
        BOOST_TEST(castel::max_abs(c.evaluate(params[i], Extrapolation::error, side) - points[i]) <=
                   tol * (1.0 + castel::max_abs(points[i])));
      }
    }
}

// The largest jump of derivative k (k = 0 .. kmax) across the interior params, relative to
// 1 + its size.
template <int D>
std::vector<double> jumps(const BSpline<D>& c, const std::vector<double>& params, int kmax) {
  std::vector<double> worst(static_cast<std::size_t>(kmax) + 1, 0.0);
  for (std::size_t i = 1; i + 1 < params.size(); ++i) {
    const auto l = c.derivatives(params[i], kmax, Extrapolation::error, Side::left);
    const auto r = c.derivatives(params[i], kmax, Extrapolation::error, Side::right);
    for (std::size_t k = 0; k < worst.size(); ++k)
      worst[k] = std::fmax(worst[k], castel::max_abs(l[k] - r[k]) / (1.0 + castel::max_abs(l[k])));
  }
  return worst;
}

}  // namespace castel::test
