// Cubic Hermite curves: a segment given by its end points and end derivatives, and the
// composite spline through points with given tangents.
//
// On [0, 1], P(t) = p0 H0(t) + p1 H1(t) + d0 H2(t) + d1 H3(t) = [t^3 t^2 t 1] M_H G
// (Foley, van Dam, Feiner, Hughes, "Computer Graphics: Principles and Practice", 2nd ed.,
// §11.2; Hearn & Baker, "Computer Graphics with OpenGL", Hermite interpolation). Both
// forms are turned into castel's canonical Bézier and B-spline forms by the exact
// Hermite-to-Bézier relation P1 = P0 + P'(0)/3, P2 = P3 - P'(1)/3.
#pragma once

#include <array>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/parametrization.hpp"
#include "castel/vec.hpp"

namespace castel {

/// The blending functions H0 = 2t^3 - 3t^2 + 1, H1 = -2t^3 + 3t^2, H2 = t^3 - 2t^2 + t,
/// H3 = t^3 - t^2 (the columns of [t^3 t^2 t 1] M_H).
std::array<double, 4> hermite_blending(double t);

/// The `order`-th derivatives (0 to 3) of H0 .. H3 at t; any other order is an Error.
std::array<double, 4> hermite_blending_derivatives(double t, int order);

/// The cubic on [0, 1] with P(0) = p0, P(1) = p1, P'(0) = d0, P'(1) = d1, as the Bézier
/// curve with poles p0, p0 + d0/3, p1 - d1/3, p1. All coordinates must be finite.
template <int D>
Bezier<D> hermite_segment(const Vec<D>& p0, const Vec<D>& p1, const Vec<D>& d0, const Vec<D>& d1);

/// The composite cubic Hermite spline with C(params[i]) = points[i] and
/// C'(params[i]) = tangents[i] (derivatives with respect to the global parameter).
/// params default to uniform 0, 1, 2, ... (DESIGN.md: uniform for Hermite).
///
/// The result is a cubic B-spline, clamped, with every interior knot of multiplicity 3:
/// the segments are independent cubics that share only the joint point and tangent, so
/// each segment's Bézier poles are B-spline poles as they stand. On [t_i, t_i+1] with
/// h = t_i+1 - t_i they are P_i, P_i + h D_i / 3, P_i+1 - h D_i+1 / 3, P_i+1 (the local
/// parameter (t - t_i) / h scales derivatives by h).
template <int D>
BSpline<D> hermite_spline(const std::vector<Vec<D>>& points, const std::vector<Vec<D>>& tangents,
                          std::vector<double> params = {});

/// The same with params = parametrize(points, parametrization).
template <int D>
BSpline<D> hermite_spline(const std::vector<Vec<D>>& points, const std::vector<Vec<D>>& tangents,
                          Parametrization parametrization);

}  // namespace castel
