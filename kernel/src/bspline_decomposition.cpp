#include "castel/bspline_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "castel/bezier_degree.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/rational.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

template <int D>
Bezier<D> bezier_from_homogeneous(const std::vector<Vec<D + 1>>& h, bool rational) {
  if (rational) return Bezier<D>::from_homogeneous(h);
  std::vector<Vec<D>> poles(h.size());
  for (std::size_t i = 0; i < h.size(); ++i)
    for (int j = 0; j < D; ++j) poles[i][j] = h[i][j];
  return Bezier<D>(std::move(poles));
}

// Equal to rounding: within 4 ulps of the larger coordinate.
template <int D>
bool points_meet(const Vec<D>& a, const Vec<D>& b) {
  const double scale = std::max(max_abs(a), max_abs(b));
  return max_abs(a - b) <= 4 * std::numeric_limits<double>::epsilon() * scale;
}

void check_range(double first, double last, const std::string& what) {
  check_finite(first, what + "first");
  check_finite(last, what + "last");
  if (!(first < last))
    throw Error(what + "last = " + fmt_number(last) + " must be greater than " + what +
                "first = " + fmt_number(first));
}

}  // namespace

template <int D>
detail::HomogeneousBSpline<D> detail::bezier_homogeneous(const BSpline<D>& c) {
  auto h = detail::clamped_homogeneous(c);
  const int p = h.degree;
  const Domain dom = c.domain();
  std::vector<double> extra;
  for (std::size_t i = 0; i < h.knots.size();) {
    std::size_t j = i;
    while (j + 1 < h.knots.size() && h.knots[j + 1] == h.knots[i]) ++j;
    const int s = static_cast<int>(j - i + 1);
    if (h.knots[i] > dom.first && h.knots[i] < dom.last && s < p)
      extra.insert(extra.end(), static_cast<std::size_t>(p - s), h.knots[i]);
    i = j + 1;
  }
  detail::refine_knots_in_place(h, extra);
  return h;
}

template <int D>
std::vector<BezierPiece<D>> decompose_to_bezier(const BSpline<D>& c) {
  const auto h = detail::bezier_homogeneous(c);
  const int p = h.degree;
  std::vector<BezierPiece<D>> pieces;
  const int n = static_cast<int>(h.poles.size());
  for (int i = p; i < n; ++i) {
    if (!(h.knots[i] < h.knots[i + 1])) continue;
    std::vector<Vec<D + 1>> q(h.poles.begin() + (i - p), h.poles.begin() + i + 1);
    pieces.push_back({bezier_from_homogeneous<D>(q, h.rational), h.knots[i], h.knots[i + 1]});
  }
  return pieces;
}

template <int D>
BSpline<D> to_bspline(const Bezier<D>& b, double first, double last) {
  check_range(first, last, "");
  const auto k = static_cast<std::size_t>(b.degree()) + 1;
  std::vector<double> knots(k, first);
  knots.insert(knots.end(), k, last);
  return BSpline<D>(b.degree(), std::move(knots), b.poles(), b.weights());
}

template <int D>
BSpline<D> from_bezier_pieces(const std::vector<BezierPiece<D>>& pieces) {
  if (pieces.empty()) throw Error("pieces: at least 1 is needed, got 0");
  int p = 0;
  bool rational = false;
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const std::string name = fmt_index("pieces", k) + ".";
    check_range(pieces[k].first, pieces[k].last, name);
    if (k > 0 && pieces[k].first != pieces[k - 1].last)
      throw Error(name + "first = " + fmt_number(pieces[k].first) + " differs from " +
                  fmt_index("pieces", k - 1) + ".last = " + fmt_number(pieces[k - 1].last) +
                  ": the ranges must be contiguous");
    p = std::max(p, pieces[k].curve.degree());
    rational = rational || pieces[k].curve.is_rational();
  }
  detail::HomogeneousBSpline<D> h{p, std::vector<double>(static_cast<std::size_t>(p) + 1, pieces[0].first), {}, rational};
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const Bezier<D>& b = pieces[k].curve;
    auto q = (b.degree() < p ? elevate_degree(b, p - b.degree()) : b).homogeneous();
    if (k > 0) {
      const Vec<D> end = project<D>(h.poles.back()), start = project<D>(q.front());
      const bool meet = points_meet(end, start);
      h.knots.insert(h.knots.end(), static_cast<std::size_t>(meet ? p : p + 1), pieces[k].first);
      if (meet) {
        const double scale = h.poles.back()[D] / q.front()[D];
        for (auto& v : q) v *= scale;
        q.erase(q.begin());
      }
    }
    h.poles.insert(h.poles.end(), q.begin(), q.end());
  }
  h.knots.insert(h.knots.end(), static_cast<std::size_t>(p) + 1, pieces.back().last);
  return detail::from_homogeneous(h);
}

template std::vector<BezierPiece<2>> decompose_to_bezier(const BSpline<2>&);
template std::vector<BezierPiece<3>> decompose_to_bezier(const BSpline<3>&);
template detail::HomogeneousBSpline<2> detail::bezier_homogeneous(const BSpline<2>&);
template detail::HomogeneousBSpline<3> detail::bezier_homogeneous(const BSpline<3>&);
template BSpline<2> to_bspline(const Bezier<2>&, double, double);
template BSpline<3> to_bspline(const Bezier<3>&, double, double);
template BSpline<2> from_bezier_pieces(const std::vector<BezierPiece<2>>&);
template BSpline<3> from_bezier_pieces(const std::vector<BezierPiece<3>>&);

}  // namespace castel
