#include "castel/bezier.hpp"

#include <cmath>
#include <span>
#include <string>

#include "castel/compensated_de_boor.hpp"
#include "castel/error.hpp"
#include "castel/validation.hpp"
#include "castel/rational.hpp"

namespace castel {

double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  if (k > n - k) k = n - k;
  double c = 1.0;
  // Each partial product c * (n - k + i) / i is itself a binomial coefficient, so it is an
  // integer and exact while below 2^53.
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  return c;
}

std::vector<double> bernstein_basis(int n, double t) {
  std::vector<double> b(static_cast<std::size_t>(n) + 1, 0.0);
  b[0] = 1.0;
  const double s = 1.0 - t;
  for (int j = 1; j <= n; ++j) {
    double saved = 0.0;
    for (int k = 0; k < j; ++k) {
      const double temp = b[k];
      b[k] = saved + s * temp;
      saved = t * temp;
    }
    b[j] = saved;
  }
  return b;
}


template <int D>
Bezier<D>::Bezier(std::vector<Vec<D>> poles, std::vector<double> weights)
    : poles_(std::move(poles)), weights_(std::move(weights)) {
  check_points(poles_, 2, "poles");
  check_degree(degree());
  check_weights(weights_, poles_.size());
}

template <int D>
std::vector<Vec<D + 1>> Bezier<D>::homogeneous() const {
  std::vector<Vec<D + 1>> h(poles_.size());
  for (std::size_t i = 0; i < poles_.size(); ++i)
    h[i] = lift<D>(poles_[i], weight(static_cast<int>(i)));
  return h;
}

template <int D>
Bezier<D> Bezier<D>::from_homogeneous(const std::vector<Vec<D + 1>>& h) {
  std::vector<double> w(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) w[i] = h[i][D];
  check_weights(w, h.size());  // before dividing by them
  std::vector<Vec<D>> p(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) p[i] = project<D>(h[i]);
  return Bezier(std::move(p), std::move(w));
}

template <int D>
Vec<D> Bezier<D>::evaluate(double t, Extrapolation policy) const {
  t = apply_extrapolation(t, 0.0, 1.0, policy);
  Vec<D> point;
  compensated_bezier_derivatives<D>(poles_, weights_, t, std::span(&point, 1));
  return point;
}

namespace {

// sum_i C(n,i) t^i (1-t)^(n-i) q[i] by nested multiplication (Farin, "Curves and Surfaces
// for CAGD", 5th ed., §5.4): in s = t/(1-t) scaled by (1-t)^n for t <= 1/2, and mirrored
// in (1-t)/t for t > 1/2, so that the ratio never exceeds 1.
template <class P>
P bernstein_horner(const std::vector<P>& q, double t) {
  const int n = static_cast<int>(q.size()) - 1;
  const bool mirrored = t > 0.5;
  const double u = mirrored ? 1.0 - t : t;  // the small one
  const double v = 1.0 - u;
  const double s = u / v;
  auto pole = [&](int i) -> const P& { return mirrored ? q[n - i] : q[i]; };
  // Horner from the highest power down; C(n, i) = C(n, i + 1) (i + 1) / (n - i).
  P sum = pole(n);
  double c = 1.0;
  for (int i = n - 1; i >= 0; --i) {
    c = c * (i + 1) / (n - i);
    sum = sum * s + c * pole(i);
  }
  return sum * std::pow(v, n);
}

}  // namespace

template <int D>
Vec<D> Bezier<D>::evaluate_bernstein(double t, Extrapolation policy) const {
  t = apply_extrapolation(t, 0.0, 1.0, policy);
  if (t == 0.0) return poles_.front();
  if (t == 1.0) return poles_.back();
  if (!is_rational()) return bernstein_horner(poles_, t);
  return project<D>(bernstein_horner(homogeneous(), t));
}

template <int D>
std::vector<Vec<D>> Bezier<D>::derivatives(double t, int k, Extrapolation policy) const {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
  t = apply_extrapolation(t, 0.0, 1.0, policy);
  std::vector<Vec<D>> d(static_cast<std::size_t>(k) + 1);
  compensated_bezier_derivatives<D>(poles_, weights_, t, std::span(d));
  return d;
}

template <int D>
Bezier<D> Bezier<D>::hodograph() const {
  if (is_rational())
    throw Error("hodograph: the derivative of a rational Bezier curve is not a Bezier curve "
                "of the same degree; use derivatives(t, k)");
  const int n = degree();
  if (n == 1) {
    // A constant derivative: a degenerate Bézier of degree 1 with equal poles.
    const Vec<D> d = poles_[1] - poles_[0];
    return Bezier({d, d});
  }
  std::vector<Vec<D>> h(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) h[i] = static_cast<double>(n) * (poles_[i + 1] - poles_[i]);
  return Bezier(std::move(h));
}

template class Bezier<2>;
template class Bezier<3>;

}  // namespace castel
