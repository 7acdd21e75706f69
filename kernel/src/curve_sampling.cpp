#include "castel/curve_sampling.hpp"

#include <cmath>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

namespace {

void check_count(std::size_t n) {
  if (n < 2) throw Error("n = " + std::to_string(n) + " must be >= 2 (both ends are samples)");
}

template <int D>
std::vector<Vec<D>> points_at(const BSpline<D>& curve, const std::vector<double>& params) {
  std::vector<Vec<D>> points;
  points.reserve(params.size());
  // The end of the domain from its left, so that a curve that breaks there ends where it should.
  for (std::size_t i = 0; i < params.size(); ++i)
    points.push_back(curve.evaluate(params[i], Extrapolation::error, i + 1 == params.size() ? Side::left : Side::right));
  return points;
}

}  // namespace

std::vector<double> uniform_parameters(const Domain& domain, std::size_t n) {
  check_count(n);
  if (!std::isfinite(domain.first) || !std::isfinite(domain.last) || !(domain.first <= domain.last))
    throw Error("domain = [" + fmt_number(domain.first) + ", " + fmt_number(domain.last) +
                "] must be a finite interval");
  std::vector<double> t(n);
  const double steps = static_cast<double>(n - 1);
  for (std::size_t i = 0; i < n; ++i) t[i] = domain.first + domain.length() * (static_cast<double>(i) / steps);
  t.back() = domain.last;
  return t;
}

template <int D>
CurveSamples<D> uniform_samples(const BSpline<D>& curve, std::size_t n) {
  CurveSamples<D> out;
  out.params = uniform_parameters(curve.domain(), n);
  out.points = points_at(curve, out.params);
  return out;
}

template <int D>
ArcLengthSamples<D> arc_length_samples(const BSpline<D>& curve, std::size_t n, double tolerance) {
  check_count(n);
  if (!std::isfinite(tolerance) || !(tolerance > 0))
    throw Error("tolerance = " + fmt_number(tolerance) + " must be finite and > 0");
  const Domain dom = curve.domain();
  // The knot spans and the arc length up to each span's start: every later integral runs
  // within one span, from its start, so the errors never add up along the curve.
  const std::vector<double> cuts = detail::smooth_pieces(curve, dom.first, dom.last);
  const std::size_t pieces = cuts.size() - 1;
  const double piece_tol = tolerance / (8.0 * static_cast<double>(pieces));
  std::vector<double> start_length(cuts.size(), 0.0);
  for (std::size_t k = 0; k < pieces; ++k)
    start_length[k + 1] = start_length[k] + arc_length(curve, cuts[k], cuts[k + 1], piece_tol).length;
  ArcLengthSamples<D> out;
  out.tolerance = tolerance;
  out.length = start_length.back();
  out.spacing = out.length / static_cast<double>(n - 1);
  out.params.assign(n, dom.first);
  out.params.back() = dom.last;
  const double root_tol = tolerance / 8.0, quadrature_tol = tolerance / 8.0;
  std::size_t k = 0;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double s = out.spacing * static_cast<double>(i);
    while (k + 1 < pieces && start_length[k + 1] < s) ++k;
    // L(t) - s on [cuts[k], cuts[k + 1]], where it changes sign (L increases).
    double lo = std::max(cuts[k], out.params[i - 1]), hi = cuts[k + 1];
    const auto residual = [&](double t) {
      return start_length[k] + arc_length(curve, cuts[k], t, quadrature_tol).length - s;
    };
    // The first guess: the span's length spread evenly over its parameters.
    const double span_length = start_length[k + 1] - start_length[k];
    double t = cuts[k] + (cuts[k + 1] - cuts[k]) * (span_length > 0 ? (s - start_length[k]) / span_length : 0.5);
    if (!(t > lo && t < hi)) t = 0.5 * (lo + hi);
    for (int iter = 0; iter < 200; ++iter) {
      const double f = residual(t);
      if (std::fabs(f) <= root_tol) break;
      (f > 0 ? hi : lo) = t;
      const double speed = detail::speed(curve, t);
      double next = speed > 0 ? t - f / speed : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      if (next == t || !(lo < hi)) break;  // the bracket is one ulp: t is as good as doubles get
      t = next;
    }
    out.params[i] = t;
  }
  out.points = points_at(curve, out.params);
  return out;
}

template CurveSamples<2> uniform_samples<2>(const BSpline<2>&, std::size_t);
template CurveSamples<3> uniform_samples<3>(const BSpline<3>&, std::size_t);
template ArcLengthSamples<2> arc_length_samples<2>(const BSpline<2>&, std::size_t, double);
template ArcLengthSamples<3> arc_length_samples<3>(const BSpline<3>&, std::size_t, double);

}  // namespace castel
