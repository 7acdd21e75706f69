#include "castel/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

#include "castel/collocation.hpp"
#include "castel/compensated_de_boor.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

std::string knot(std::size_t i) { return fmt_index("knots", i); }

void check_knots(int p, const std::vector<double>& u, std::size_t pole_count) {
  const std::size_t expected = pole_count + static_cast<std::size_t>(p) + 1;
  if (u.size() != expected)
    throw Error("knots: " + std::to_string(expected) + " are needed (poles " +
                std::to_string(pole_count) + " + degree " + std::to_string(p) + " + 1), got " +
                std::to_string(u.size()));
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u[i])) check_finite(u[i], knot(i));  // the name formatted only for the message
    if (i > 0 && u[i] < u[i - 1])
      throw Error("knots must be non-decreasing: " + knot(i) + " = " + fmt_number(u[i]) + " < " +
                  knot(i - 1) + " = " + fmt_number(u[i - 1]));
  }
  const std::size_t first = static_cast<std::size_t>(p), last = pole_count;
  if (!(u[last] > u[first]))
    throw Error("knots: the domain [" + knot(first) + ", " + knot(last) + "] = [" +
                fmt_number(u[first]) + ", " + fmt_number(u[last]) + "] is empty");
  // Multiplicities: at most p + 1 anywhere. Inside the domain p + 1 is a break where the
  // curve may jump (the two sides are separate pieces, as in a Bezier decomposition).
  for (std::size_t i = 0; i < u.size();) {
    std::size_t j = i;
    while (j + 1 < u.size() && u[j + 1] == u[i]) ++j;
    const std::size_t mult = j - i + 1;
    const bool interior = u[i] > u[first] && u[i] < u[last];
    const std::size_t limit = static_cast<std::size_t>(p) + 1;
    if (mult > limit)
      throw Error(knot(i) + " = " + fmt_number(u[i]) + " has multiplicity " +
                  std::to_string(mult) + ", more than degree + 1 = " + std::to_string(limit) +
                  (interior ? " inside the domain" : " at an end"));
    i = j + 1;
  }
}

template <int D>
void check_periodic(int p, const std::vector<double>& u, const std::vector<Vec<D>>& poles,
                    const std::vector<double>& weights) {
  const std::size_t n = poles.size(), pp = static_cast<std::size_t>(p);
  if (n < 2 * pp)
    throw Error("poles: a periodic curve of degree " + std::to_string(p) + " needs at least " +
                std::to_string(2 * pp) + " poles (stored unwrapped), got " + std::to_string(n));
  const std::size_t m = n - pp;  // distinct poles
  for (std::size_t i = 0; i < pp; ++i) {
    if (!(poles[m + i] == poles[i]))
      throw Error("poles: a periodic curve repeats its first degree poles at its end: " +
                  fmt_index("poles", m + i) + " differs from " + fmt_index("poles", i));
    if (!weights.empty() && weights[m + i] != weights[i])
      throw Error("weights: a periodic curve repeats its first degree weights at its end: " +
                  fmt_index("weights", m + i) + " differs from " + fmt_index("weights", i));
  }
  const double period = u[n] - u[pp];
  // Knots far from 0 carry rounding of an ulp of their size, which no period-relative
  // tolerance covers (knots 2^20 + k/6 are 2.3e-10 apart from exact): a few ulps of the
  // largest knot are allowed too.
  const double largest = std::max(std::fabs(u.front()), std::fabs(u.back()));
  const double allowed = std::max(1e-12 * std::max(1.0, std::fabs(period)),
                                  8 * std::numeric_limits<double>::epsilon() * largest);
  for (std::size_t i = 0; i + m < u.size(); ++i) {
    const double gap = (u[i + m] - u[i]) - period;
    if (std::fabs(gap) > allowed)
      throw Error("knots: a periodic curve repeats its knot intervals with period " +
                  fmt_number(period) + ", but " + knot(i + m) + " - " + knot(i) + " = " +
                  fmt_number(u[i + m] - u[i]));
  }
}

}  // namespace

template <int D>
BSpline<D>::BSpline(int degree, std::vector<double> knots, std::vector<Vec<D>> poles,
                    std::vector<double> weights, bool periodic)
    : degree_(degree),
      knots_(std::move(knots)),
      poles_(std::move(poles)),
      weights_(std::move(weights)),
      periodic_(periodic) {
  check_degree(degree_);
  check_pole_count(poles_.size());
  check_points(poles_, static_cast<std::size_t>(degree_) + 1, "poles");
  check_knots(degree_, knots_, poles_.size());
  check_weights(weights_, poles_.size());
  if (periodic_) check_periodic(degree_, knots_, poles_, weights_);
}

template <int D>
Domain BSpline<D>::domain() const {
  return {knots_[static_cast<std::size_t>(degree_)], knots_[poles_.size()]};
}

template <int D>
int BSpline<D>::find_span(double t, Side side) const {
  const int p = degree_, n = pole_count();
  // Spans of non-zero length only: [knots[p], knots[n]] is split at distinct knots.
  if (side == Side::right) {
    if (t >= knots_[n]) {  // the last non-empty span, closed at the right end
      int i = n - 1;
      while (i > p && knots_[i] == knots_[i + 1]) --i;
      return i;
    }
    if (t < knots_[p]) return p;
    // The last i in [p, n-1] with knots[i] <= t.
    auto it = std::upper_bound(knots_.begin() + p, knots_.begin() + n, t);
    return static_cast<int>(it - knots_.begin()) - 1;
  }
  if (t <= knots_[p]) {  // the first non-empty span, closed at the left end
    int i = p;
    while (i < n - 1 && knots_[i] == knots_[i + 1]) ++i;
    return i;
  }
  if (t > knots_[n]) return n - 1;
  // The first i in [p, n-1] with t <= knots[i+1].
  auto it = std::lower_bound(knots_.begin() + p + 1, knots_.begin() + n + 1, t);
  return static_cast<int>(it - knots_.begin()) - 1;
}

template <int D>
double BSpline<D>::wrap(double t) const {
  const Domain dom = domain();
  if (t >= dom.first && t <= dom.last) return t;
  const double period = dom.length();
  double r = std::fmod(t - dom.first, period);
  if (r < 0) r += period;
  return dom.first + r;
}

std::vector<std::vector<double>> basis_function_derivatives(int span, double t, int p, int k,
                                                            const std::vector<double>& u) {
  BasisFunctionDerivatives basis(p, k);
  const auto W = static_cast<std::size_t>(p) + 1;
  std::vector<double> flat((static_cast<std::size_t>(k) + 1) * W);
  basis.all(span, t, k, u, flat);
  std::vector<std::vector<double>> ders(static_cast<std::size_t>(k) + 1);
  for (std::size_t j = 0; j < ders.size(); ++j)
    ders[j].assign(flat.begin() + static_cast<std::ptrdiff_t>(j * W), flat.begin() + static_cast<std::ptrdiff_t>((j + 1) * W));
  return ders;
}

template <int D>
double BSpline<D>::parameter(double t, Extrapolation policy) const {
  const Domain dom = domain();
  if (!periodic_) return apply_extrapolation(t, dom.first, dom.last, policy);
  // A periodic curve follows the policy too: extend continues it around its period.
  check_finite(t, "t");
  if (policy == Extrapolation::error && (t < dom.first || t > dom.last))
    throw Error("t = " + fmt_number(t) + " is outside the period [" + fmt_number(dom.first) +
                ", " + fmt_number(dom.last) +
                "] of a periodic curve (extrapolation policy: error; extend wraps it)");
  return policy == Extrapolation::clamp ? std::clamp(t, dom.first, dom.last) : wrap(t);
}

// out[0..k] at t: the span's piece by compensated de Boor.
template <int D>
void BSpline<D>::derivatives_into(double t, Extrapolation policy, Side side,
                                  std::span<Vec<D>> out) const {
  t = parameter(t, policy);
  const SpanPiece piece = span_piece(find_span(t, side));
  compensated_derivatives<D>(degree_, piece.knots, piece.poles, piece.weights, t, out);
}

template <int D>
typename BSpline<D>::SpanPiece BSpline<D>::span_piece(int span) const {
  const auto P = static_cast<std::size_t>(degree_);
  const auto first = static_cast<std::size_t>(span) - P;
  return {std::span(knots_).subspan(first + 1, 2 * P), std::span(poles_).subspan(first, P + 1),
          is_rational() ? std::span(weights_).subspan(first, P + 1) : std::span<const double>()};
}

template <int D>
std::vector<Vec<D>> BSpline<D>::derivatives(double t, int k, Extrapolation policy,
                                            Side side) const {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
  std::vector<Vec<D>> d(static_cast<std::size_t>(k) + 1);
  derivatives_into(t, policy, side, std::span(d));
  return d;
}

template <int D>
Vec<D> BSpline<D>::evaluate(double t, Extrapolation policy, Side side) const {
  t = parameter(t, policy);
  const SpanPiece piece = span_piece(find_span(t, side));
  // At a knot of multiplicity >= p the curve passes through a pole (The NURBS Book §2.3,
  // property P2.4 at a clamped end): that pole, exactly, without the compensated evaluation.
  const auto p = static_cast<std::size_t>(degree_);
  if (t == piece.knots[p - 1] && piece.knots[0] == t) return piece.poles[0];
  if (t == piece.knots[p] && piece.knots[2 * p - 1] == t) return piece.poles[p];
  Vec<D> point;
  compensated_derivatives<D>(degree_, piece.knots, piece.poles, piece.weights, t, std::span(&point, 1));
  return point;
}

template <int D>
std::vector<std::pair<double, int>> BSpline<D>::interior_knots() const {
  std::vector<std::pair<double, int>> out;
  const Domain dom = domain();
  for (std::size_t i = 0; i < knots_.size();) {
    std::size_t j = i;
    while (j + 1 < knots_.size() && knots_[j + 1] == knots_[i]) ++j;
    if (knots_[i] > dom.first && knots_[i] < dom.last)
      out.emplace_back(knots_[i], static_cast<int>(j - i + 1));
    i = j + 1;
  }
  return out;
}

template class BSpline<2>;
template class BSpline<3>;

}  // namespace castel
