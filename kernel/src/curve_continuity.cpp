#include "castel/curve_continuity.hpp"

#include <algorithm>

#include "castel/bounding_box.hpp"

namespace castel {

namespace {

// One side of a place: d[0..3] in the direction of travel and the width of the knot span
// they are seen over.
template <int D>
struct SideDerivatives {
  std::vector<Vec<D>> d;
  double scale;
};

template <int D>
double span_width(const BSpline<D>& curve, double t, Side side) {
  const int i = curve.find_span(t, side);
  const auto& k = curve.knots();
  return k[static_cast<std::size_t>(i) + 1] - k[static_cast<std::size_t>(i)];
}

template <int D>
SideDerivatives<D> one_side(const BSpline<D>& curve, double t, Side side) {
  return {curve.derivatives(t, 3, Extrapolation::error, side), span_width(curve, t, side)};
}

// At the curve's start or end, in the direction of travel.
template <int D>
SideDerivatives<D> end_derivatives(const ChainLink<D>& link, bool at_end) {
  // Leaving a reversed curve means leaving its parameter start, running backwards.
  const bool parameter_end = at_end != link.reversed;
  auto s = one_side(*link.curve, end_parameter(link, at_end), parameter_end ? Side::left : Side::right);
  if (link.reversed) s.d = reversed_derivatives<D>(std::move(s.d));
  return s;
}

template <int D>
double size_of(const BSpline<D>& curve) {
  return bounding_box(curve.poles()).diagonal();
}

// The tolerances with the straight-curvature floor filled in for curves of size L.
ContinuityTolerances with_floor(ContinuityTolerances tol, double size) {
  if (!tol.straight_curvature) tol.straight_curvature = size > 0 ? 8 * tol.position / (size * size) : 0.0;
  return tol;
}

template <int D>
JointContinuity analyse(const SideDerivatives<D>& in, const SideDerivatives<D>& out, const ContinuityTolerances& tol) {
  return analyse_joint<D>(in.d, out.d, tol, in.scale, out.scale);
}

}  // namespace

template <int D>
std::vector<KnotContinuity> knot_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances) {
  std::vector<KnotContinuity> out;
  const ContinuityTolerances tol = with_floor(tolerances, size_of(curve));
  for (const auto& [t, m] : curve.interior_knots())
    out.push_back({t, m, analyse(one_side(curve, t, Side::left), one_side(curve, t, Side::right), tol)});
  return out;
}

template <int D>
std::optional<JointContinuity> seam_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances) {
  const Domain d = curve.domain();
  // Most curves are open: their ends are compared before any derivative is taken.
  if (!curve.is_periodic() && !(distance(curve.evaluate(d.last, Extrapolation::error, Side::left), curve.evaluate(d.first)) <= tolerances.position))
    return std::nullopt;
  const ChainLink<D> link{&curve, false};
  return analyse(end_derivatives(link, true), end_derivatives(link, false), with_floor(tolerances, size_of(curve)));
}

template <int D>
std::vector<JointContinuity> chain_continuity(const std::vector<ChainLink<D>>& links, bool closed,
                                              const ContinuityTolerances& tolerances) {
  std::vector<JointContinuity> out;
  const std::size_t n = links.size();
  const std::size_t joints = n < 2 ? (closed && n == 1 ? 1 : 0) : (closed ? n : n - 1);
  for (std::size_t i = 0; i < joints; ++i) {
    const ChainLink<D>&a = links[i], &b = links[(i + 1) % n];
    const double size = std::max(size_of(*a.curve), size_of(*b.curve));
    out.push_back(analyse(end_derivatives(a, true), end_derivatives(b, false), with_floor(tolerances, size)));
  }
  return out;
}

template std::vector<KnotContinuity> knot_continuity<2>(const BSpline<2>&, const ContinuityTolerances&);
template std::vector<KnotContinuity> knot_continuity<3>(const BSpline<3>&, const ContinuityTolerances&);
template std::optional<JointContinuity> seam_continuity<2>(const BSpline<2>&, const ContinuityTolerances&);
template std::optional<JointContinuity> seam_continuity<3>(const BSpline<3>&, const ContinuityTolerances&);
template std::vector<JointContinuity> chain_continuity<2>(const std::vector<ChainLink<2>>&, bool,
                                                          const ContinuityTolerances&);
template std::vector<JointContinuity> chain_continuity<3>(const std::vector<ChainLink<3>>&, bool,
                                                          const ContinuityTolerances&);

}  // namespace castel
