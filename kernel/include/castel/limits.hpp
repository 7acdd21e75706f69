// The largest curves castel builds. Above them a constructor throws castel::Error saying
// which limit was passed, instead of running out of memory or time.
#pragma once

#include <cstddef>

namespace castel {

/// The largest degree of a Bézier or B-spline curve: OCCT's (Geom_BSplineCurve::MaxDegree()),
/// so that every castel curve converts to OCCT exactly. Evaluation costs O(degree^2) a point.
inline constexpr int max_degree = 25;

/// The most poles of one curve (and nodes of a Lagrange interpolant): 10^7, 240 MB of 3D
/// poles. The kernel's own operations stay within a small multiple of a curve's size.
inline constexpr std::size_t max_poles = 10'000'000;

/// The range of weights: every weight in [1e-100, 1e100]. Then w(t) >= 1e-100 (a convex
/// combination of the weights) and no product w P or quotient by w(t) of the evaluation
/// overflows or underflows for coordinates up to 1e200. Scaling all weights by one factor
/// leaves a rational curve unchanged, so any weights with max / min <= 1e200 fit.
inline constexpr double min_weight = 1e-100;
inline constexpr double max_weight = 1e100;

/// The most nodes of a Lagrange interpolant: its barycentric weights cost O(n^2) to build
/// (10^8 operations here). Its degree is nodes - 1, not bound by max_degree: the
/// barycentric form is stable at any degree on good nodes (Berrut and Trefethen 2004).
inline constexpr std::size_t max_lagrange_nodes = 10'000;

}  // namespace castel
