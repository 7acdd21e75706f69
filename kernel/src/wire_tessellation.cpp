#include "castel/wire_tessellation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

namespace {

template <int D>
void check_links(const std::vector<ChainLink<D>>& links) {
  if (links.empty()) throw Error("links must hold at least one curve");
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].curve == nullptr) throw Error(fmt_index("links", i) + ".curve is null");
}

// The tessellation run the other way: vertex i becomes vertex n - 1 - i.
template <int D>
void reverse_in_place(Tessellation<D>& t) {
  const std::size_t n = t.points.size();
  std::reverse(t.params.begin(), t.params.end());
  std::reverse(t.points.begin(), t.points.end());
  std::reverse(t.deviation_bounds.begin(), t.deviation_bounds.end());
  std::reverse(t.forced.begin(), t.forced.end());
  for (auto& f : t.forced) f = n - 1 - f;
}

// The bound of segment i (vertices i, i + 1) against its vertices as they are now, the
// curve's parameters in either order.
template <int D>
double segment_bound(const Tessellation<D>& t, const BSpline<D>& curve, std::size_t i, double tolerance) {
  const bool forward = t.params[i] < t.params[i + 1];
  const std::size_t a = forward ? i : i + 1, b = forward ? i + 1 : i;
  return chord_bound(curve, t.params[a], t.params[b], t.points[a], t.points[b], tolerance);
}

// Moves a polyline's end vertex to `to` (a joint's shared point, off the curve by at most
// half the tolerance) and certifies the end segment again against it; where that is over
// the tolerance, the segment is halved at its middle parameter (a vertex on the curve) until
// it holds: the bound of a chord ending at `to` tends to the distance moved, below tol / 2.
template <int D>
void move_end(Tessellation<D>& t, const BSpline<D>& curve, bool last, const Vec<D>& to, double tolerance) {
  Vec<D>& v = last ? t.points.back() : t.points.front();
  if (v == to) return;
  v = to;
  for (int k = 0; k < 64; ++k) {
    const std::size_t i = last ? t.points.size() - 2 : 0;
    const double bound = segment_bound(t, curve, i, tolerance);
    t.deviation_bounds[i] = bound;
    if (bound <= tolerance) return;
    const double m = 0.5 * (t.params[i] + t.params[i + 1]);
    const auto at = static_cast<std::ptrdiff_t>(i + 1);
    t.params.insert(t.params.begin() + at, m);
    t.points.insert(t.points.begin() + at, curve.evaluate(m));
    t.deviation_bounds.insert(t.deviation_bounds.begin() + at, 0.0);
    for (auto& f : t.forced)
      if (f > i) ++f;
    // The half away from the moved vertex joins two curve points.
    const std::size_t inner = last ? i : i + 1;
    t.deviation_bounds[inner] = segment_bound(t, curve, inner, tolerance);
  }
}

}  // namespace

template <int D>
WireTessellation<D> join_tessellations(const std::vector<ChainLink<D>>& links, std::vector<Tessellation<D>> forward,
                                       bool closed, double tolerance) {
  check_links(links);
  if (forward.size() != links.size())
    throw Error("forward holds " + std::to_string(forward.size()) + " tessellations for " +
                std::to_string(links.size()) + " links");
  if (!std::isfinite(tolerance) || !(tolerance > 0))
    throw Error("tolerance = " + fmt_number(tolerance) + " must be finite and > 0");
  for (std::size_t i = 0; i < forward.size(); ++i)
    if (forward[i].points.size() < 2 || forward[i].deviation_bounds.size() + 1 != forward[i].points.size())
      throw Error(fmt_index("forward", i) + " must have at least 2 points and one bound per segment");
  WireTessellation<D> out;
  out.closed = closed;
  out.curves = std::move(forward);
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].reversed) reverse_in_place(out.curves[i]);
  const std::size_t n = links.size(), joint_count = closed ? n : n - 1;
  out.watertight = true;
  for (std::size_t j = 0; j < joint_count; ++j) {
    Tessellation<D>& in = out.curves[j];
    Tessellation<D>& next = out.curves[(j + 1) % n];
    TessellatedJoint<D> joint;
    const Vec<D> a = in.points.back(), b = next.points.front();
    joint.gap = distance(a, b);
    joint.shared = joint.gap <= tolerance;
    if (joint.shared) {
      joint.point = a == b ? a : 0.5 * (a + b);
      move_end(in, *links[j].curve, true, joint.point, tolerance);
      move_end(next, *links[(j + 1) % n].curve, false, joint.point, tolerance);
    }
    out.watertight = out.watertight && joint.shared;
    out.joints.push_back(joint);
  }
  for (auto& t : out.curves) {
    t.max_deviation = t.deviation_bounds.empty() ? 0.0 : *std::max_element(t.deviation_bounds.begin(), t.deviation_bounds.end());
    out.max_deviation = std::max(out.max_deviation, t.max_deviation);
  }
  // The wire's polyline: a shared joint's vertex once.
  for (std::size_t i = 0; i < n; ++i) {
    const auto& pts = out.curves[i].points;
    const bool skip_first = i > 0 && out.joints[i - 1].shared;
    out.link_starts.push_back(out.points.size() - (skip_first ? 1 : 0));
    out.points.insert(out.points.end(), pts.begin() + (skip_first ? 1 : 0), pts.end());
  }
  // A closed wire ends at its first point: already there when the last joint is shared
  // (its vertex is the first point too), else the gap is drawn as a segment.
  if (closed && !out.joints.back().shared) out.points.push_back(out.points.front());
  return out;
}

template <int D>
WireTessellation<D> tessellate_wire(const std::vector<ChainLink<D>>& links, bool closed,
                                    const TessellationOptions& options) {
  check_links(links);
  std::vector<Tessellation<D>> forward;
  forward.reserve(links.size());
  for (std::size_t i = 0; i < links.size(); ++i) {
    try {
      forward.push_back(tessellate(*links[i].curve, options));
    } catch (const Error& e) {
      throw Error(fmt_index("links", i) + ": " + e.what());
    }
  }
  return join_tessellations(links, std::move(forward), closed, options.tolerance);
}

template WireTessellation<2> tessellate_wire<2>(const std::vector<ChainLink<2>>&, bool, const TessellationOptions&);
template WireTessellation<3> tessellate_wire<3>(const std::vector<ChainLink<3>>&, bool, const TessellationOptions&);
template WireTessellation<2> join_tessellations<2>(const std::vector<ChainLink<2>>&, std::vector<Tessellation<2>>, bool,
                                                   double);
template WireTessellation<3> join_tessellations<3>(const std::vector<ChainLink<3>>&, std::vector<Tessellation<3>>, bool,
                                                   double);

}  // namespace castel
