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

// Moves a polyline's end vertex to `to`; the segment it ends grows by the distance moved,
// rounded up so that the bound stays a bound.
template <int D>
void move_end(Tessellation<D>& t, bool last, const Vec<D>& to) {
  Vec<D>& v = last ? t.points.back() : t.points.front();
  const double moved = distance(v, to);
  v = to;
  if (moved > 0 && !t.deviation_bounds.empty()) {
    double& bound = last ? t.deviation_bounds.back() : t.deviation_bounds.front();
    bound = std::nextafter(bound + moved, std::numeric_limits<double>::infinity());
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
      move_end(in, true, joint.point);
      move_end(next, false, joint.point);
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
