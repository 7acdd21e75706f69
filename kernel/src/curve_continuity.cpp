#include "castel/curve_continuity.hpp"

namespace castel {

namespace {

// d[0..3] at the curve's start or end, in the direction of travel.
template <int D>
std::vector<Vec<D>> end_derivatives(const ChainLink<D>& link, bool at_end) {
  // Leaving a reversed curve means leaving its parameter start, running backwards.
  const bool parameter_end = at_end != link.reversed;
  auto d = link.curve->derivatives(end_parameter(link, at_end), 3, Extrapolation::error,
                                   parameter_end ? Side::left : Side::right);
  return link.reversed ? reversed_derivatives<D>(std::move(d)) : d;
}

}  // namespace

template <int D>
std::vector<KnotContinuity> knot_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances) {
  std::vector<KnotContinuity> out;
  for (const auto& [t, m] : curve.interior_knots())
    out.push_back({t, m,
                   analyse_joint<D>(curve.derivatives(t, 3, Extrapolation::error, Side::left),
                                    curve.derivatives(t, 3, Extrapolation::error, Side::right), tolerances)});
  return out;
}

template <int D>
std::optional<JointContinuity> seam_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances) {
  const Domain d = curve.domain();
  // Most curves are open: their ends are compared before any derivative is taken.
  if (!curve.is_periodic() && !(distance(curve.evaluate(d.last, Extrapolation::error, Side::left), curve.evaluate(d.first)) <= tolerances.position))
    return std::nullopt;
  const ChainLink<D> link{&curve, false};
  return analyse_joint<D>(end_derivatives(link, true), end_derivatives(link, false), tolerances);
}

template <int D>
std::vector<JointContinuity> chain_continuity(const std::vector<ChainLink<D>>& links, bool closed,
                                              const ContinuityTolerances& tolerances) {
  std::vector<JointContinuity> out;
  const std::size_t n = links.size();
  const std::size_t joints = n < 2 ? (closed && n == 1 ? 1 : 0) : (closed ? n : n - 1);
  for (std::size_t i = 0; i < joints; ++i)
    out.push_back(analyse_joint<D>(end_derivatives(links[i], true), end_derivatives(links[(i + 1) % n], false),
                                   tolerances));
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
