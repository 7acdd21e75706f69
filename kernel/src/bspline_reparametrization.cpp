#include "castel/bspline_reparametrization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

// mapped[i] is the image of source knot value source[i] under an increasing map of the
// domain onto [first, last] (the ends set exactly by the caller), rounded. Rounding may push a
// value onto an end or across it; such values are moved to the nearest double on their own
// side (an error of one ulp of the end, within the rounding already made). Returns the index
// of the first value that still lands on its neighbour although their sources differ (the
// knot structure cannot be kept), or npos.
std::size_t keep_knot_structure(std::vector<double>& mapped, const std::vector<double>& source,
                                std::size_t domain_first, std::size_t domain_last) {
  const double first = mapped[domain_first], last = mapped[domain_last];
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    if (mapped[i] == first && source[i] == source[domain_first]) continue;
    if (mapped[i] == last && source[i] == source[domain_last]) continue;
    if (i < domain_first)
      mapped[i] = std::min(mapped[i], std::nextafter(first, -inf));
    else if (i > domain_last)
      mapped[i] = std::max(mapped[i], std::nextafter(last, inf));
    else
      mapped[i] = std::clamp(mapped[i], std::nextafter(first, inf), std::nextafter(last, -inf));
  }
  for (std::size_t i = 1; i < mapped.size(); ++i)
    if (source[i] != source[i - 1] && !(mapped[i] > mapped[i - 1])) return i;
  return std::string::npos;
}

// A periodic curve's knots outside its domain [knots[p], knots[n]] rebuilt from those inside
// shifted by the period (m = n - p distinct poles): knots[i + m] - knots[i] is then the
// period up to one rounding, whatever the map did to the values far from the domain.
void wrap_periodic_knots(std::vector<double>& knots, std::size_t p, std::size_t n) {
  const std::size_t m = n - p;
  const double period = knots[n] - knots[p];
  for (std::size_t i = p; i-- > 0;) knots[i] = knots[i + m] - period;
  for (std::size_t i = n + 1; i < knots.size(); ++i) knots[i] = knots[i - m] + period;
}

}  // namespace

template <int D>
BSpline<D> reverse(const BSpline<D>& c) {
  const Domain dom = c.domain();
  const auto& u = c.knots();
  const std::size_t n = u.size(), p = static_cast<std::size_t>(c.degree());
  const double a = dom.first, b = dom.last;
  std::vector<double> knots(n), source(n);
  for (std::size_t i = 0; i < n; ++i) {
    source[i] = -u[n - 1 - i];  // increasing with i, as the mirrored knots are
    const double v = u[n - 1 - i];
    knots[i] = v == b ? a : v == a ? b : a + (b - v);
  }
  if (c.is_periodic()) wrap_periodic_knots(knots, p, n - 1 - p);
  // The domain ends sit at p and n - 1 - p, the same indices mirrored.
  const std::size_t k = keep_knot_structure(knots, source, p, n - 1 - p);
  if (k != std::string::npos)
    throw Error("c: its knots " + fmt_number(-source[k - 1]) + " and " + fmt_number(-source[k]) +
                " collapse into one value under rounding when mirrored onto [" + fmt_number(a) +
                ", " + fmt_number(b) + "]");
  std::vector<Vec<D>> poles(c.poles().rbegin(), c.poles().rend());
  std::vector<double> weights(c.weights().rbegin(), c.weights().rend());
  return BSpline<D>(c.degree(), std::move(knots), std::move(poles), std::move(weights),
                    c.is_periodic());
}

template <int D>
BSpline<D> reparametrize(const BSpline<D>& c, double first, double last) {
  check_finite(first, "first");
  check_finite(last, "last");
  if (!(first < last))
    throw Error("last = " + fmt_number(last) + " must be greater than first = " +
                fmt_number(first));
  const Domain dom = c.domain();
  const double scale = (last - first) / dom.length();
  const auto& u = c.knots();
  std::vector<double> knots(u.size());
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const double v = u[i];
    knots[i] = v == dom.first ? first : v == dom.last ? last : first + (v - dom.first) * scale;
  }
  const std::size_t p = static_cast<std::size_t>(c.degree()), n = c.poles().size();
  if (c.is_periodic()) wrap_periodic_knots(knots, p, n);
  const std::size_t k = keep_knot_structure(knots, u, p, n);
  if (k != std::string::npos)
    throw Error("[first, last] = [" + fmt_number(first) + ", " + fmt_number(last) + "]: " +
                fmt_index("knots", k) + " = " + fmt_number(u[k]) +
                " of c collapses onto another knot value under rounding");
  return BSpline<D>(c.degree(), std::move(knots), c.poles(), c.weights(), c.is_periodic());
}

template <int D>
BSpline<D> periodic_to_clamped(const BSpline<D>& c) {
  // Already clamped: the curve itself, bit for bit (a rational one through homogeneous
  // poles and back would move by an ulp).
  const auto& u = c.knots();
  const auto p = static_cast<std::size_t>(c.degree());
  if (!c.is_periodic() && u[0] == u[p] && u[u.size() - 1] == u[u.size() - 1 - p]) return c;
  const Domain dom = c.domain();
  return detail::from_homogeneous(detail::clamped_piece(detail::to_homogeneous(c), dom.first, dom.last));
}

template <int D>
std::optional<BSpline<D>> as_periodic(const BSpline<D>& c) {
  const auto& P = c.poles();
  const auto& w = c.weights();
  const std::size_t p = static_cast<std::size_t>(c.degree()), n = P.size();
  if (c.is_periodic() || n < 2 * p) return std::nullopt;
  for (std::size_t i = 0; i < p; ++i)
    if (!(P[n - p + i] == P[i]) || (!w.empty() && w[n - p + i] != w[i])) return std::nullopt;
  try {
    return BSpline<D>(c.degree(), c.knots(), P, w, true);
  } catch (const Error&) {
    return std::nullopt;  // the knots do not repeat: an unclamped curve that ends where it began
  }
}

template BSpline<2> reverse(const BSpline<2>&);
template BSpline<3> reverse(const BSpline<3>&);
template BSpline<2> reparametrize(const BSpline<2>&, double, double);
template BSpline<3> reparametrize(const BSpline<3>&, double, double);
template BSpline<2> periodic_to_clamped(const BSpline<2>&);
template BSpline<3> periodic_to_clamped(const BSpline<3>&);
template std::optional<BSpline<2>> as_periodic(const BSpline<2>&);
template std::optional<BSpline<3>> as_periodic(const BSpline<3>&);

}  // namespace castel
