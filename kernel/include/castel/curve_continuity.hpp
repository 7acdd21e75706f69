// Continuity inside a B-spline and along a chain of curves: every interior knot from its two
// one-sided derivatives, whatever its multiplicity says (a triple knot of a cubic may be G2);
// the seam of a closed or periodic curve; every joint between consecutive curves of a wire,
// each run in the direction the wire uses it. Each is a JointContinuity (joint_continuity.hpp).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/joint_continuity.hpp"

namespace castel {

/// An interior knot's continuity: its value, its multiplicity and the measurement.
struct KnotContinuity {
  double t = 0;
  int multiplicity = 0;
  JointContinuity joint;
};

/// Every distinct interior knot, in order, from the left and right one-sided derivatives.
template <int D>
std::vector<KnotContinuity> knot_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances = {});

/// The seam of a periodic curve, or of a clamped curve whose ends meet within the position
/// tolerance (a closed curve): from the end into the start. None for an open curve.
template <int D>
std::optional<JointContinuity> seam_continuity(const BSpline<D>& curve, const ContinuityTolerances& tolerances = {});

/// One curve of a chain and the direction it is run.
template <int D>
struct ChainLink {
  const BSpline<D>* curve;
  bool reversed = false;
};

/// The parameter where the wire leaves the link (at_end) or enters it: its domain's end or
/// start, swapped when the link is reversed.
template <int D>
double end_parameter(const ChainLink<D>& link, bool at_end) {
  const Domain d = link.curve->domain();
  return at_end != link.reversed ? d.last : d.first;
}

/// Whether the chain's last link ends where its first one starts, within `tolerance` (the
/// closure of a wire that does not say whether it is closed), each end one-sided.
template <int D>
bool chain_ends_meet(const std::vector<ChainLink<D>>& links, double tolerance) {
  if (links.empty()) return false;
  const auto end_point = [](const ChainLink<D>& link, bool at_end) {
    return link.curve->evaluate(end_parameter(link, at_end), Extrapolation::error,
                                at_end != link.reversed ? Side::left : Side::right);
  };
  return distance(end_point(links.back(), true), end_point(links.front(), false)) <= tolerance;
}

/// The joint from link i to link i + 1 (i = 0 .. n-2), and from the last to the first when
/// `closed`: the end of each (its start when reversed) into the start of the next.
template <int D>
std::vector<JointContinuity> chain_continuity(const std::vector<ChainLink<D>>& links, bool closed,
                                              const ContinuityTolerances& tolerances = {});

}  // namespace castel
