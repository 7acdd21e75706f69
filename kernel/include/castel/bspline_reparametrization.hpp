// Changes of parameter that keep the curve: reversal, affine maps of the domain, and the
// clamped form of periodic and unclamped curves. All exact up to the rounding of the knots:
// only knots change (and the pole order for reverse), except periodic_to_clamped, which is
// knot insertion (A5.1).
#pragma once

#include <optional>

#include "castel/bspline.hpp"

namespace castel {

/// C_rev(t) = C(a + b - t) on the same domain [a, b]: knots mirrored, poles and weights in
/// reverse order. A periodic curve stays periodic: its knots outside the domain are those
/// inside shifted by the period, so the period repeats up to one rounding. A mirrored knot
/// a + (b - v) is rounded; one that rounds onto or across an end is kept on its side, one
/// ulp of that end away.
/// Throws (`c: its knots ...`) if two distinct knots would round to one value.
template <int D>
BSpline<D> reverse(const BSpline<D>& c);

/// C(a + (t - first) (b - a) / (last - first)) on [first, last] (finite, first < last):
/// the knots are mapped affinely, so derivatives scale by ((b - a) / (last - first))^k.
/// A periodic curve stays periodic, its knots outside the domain rebuilt as in reverse
/// (so a domain far from 0, e.g. [2^20 - 0.5, 2^20 + 0.5], keeps the structure). Mapped
/// knots are rounded, and kept off the ends as in reverse; throws (`[first, last] = ...`)
/// if two distinct knots would round to one value, e.g. when no double lies strictly
/// between first and last for an interior knot.
template <int D>
BSpline<D> reparametrize(const BSpline<D>& c, double first, double last);

/// The same curve on the same domain with clamped ends (knots of multiplicity degree + 1 at
/// both ends, not periodic): the ends are inserted up to multiplicity degree and the poles
/// outside dropped. For periodic curves and for unclamped non-periodic ones alike; a clamped
/// curve comes back unchanged.
template <int D>
BSpline<D> periodic_to_clamped(const BSpline<D>& c);

/// The periodic curve whose unwrapped form c is, if it is one: c not periodic, with at least
/// 2 degree poles, its last `degree` poles and weights equal to its first bit for bit, and
/// its knot intervals repeating with the period (BSpline's own periodic check). Knots, poles
/// and weights stay as they are, so it is the same curve; else nullopt. Files store periodic
/// curves this way (STEP and IGES have no castel-style periodic form that reads back exactly).
template <int D>
std::optional<BSpline<D>> as_periodic(const BSpline<D>& c);

}  // namespace castel
