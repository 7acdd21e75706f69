// Sampling a curve at n places: evenly in its parameter (both ends included), or evenly in
// arc length (n points equally spaced along the curve, to a stated length tolerance).
#pragma once

#include <cstddef>
#include <vector>

#include "castel/arc_length.hpp"
#include "castel/bspline.hpp"

namespace castel {

template <int D>
struct CurveSamples {
  std::vector<double> params;  ///< increasing; the domain's ends included exactly
  std::vector<Vec<D>> points;  ///< the curve at params
};

/// n parameters evenly spaced over [domain.first, domain.last]: t_i = first + (last - first)
/// i / (n - 1), the last one exactly domain.last. Throws unless n >= 2 and the domain's ends
/// are finite with first <= last.
std::vector<double> uniform_parameters(const Domain& domain, std::size_t n);

/// The curve at uniform_parameters(curve.domain(), n).
template <int D>
CurveSamples<D> uniform_samples(const BSpline<D>& curve, std::size_t n);

template <int D>
struct ArcLengthSamples : CurveSamples<D> {
  double length = 0;     ///< the curve's arc length (arc_length.hpp, to tolerance / 8)
  double spacing = 0;    ///< length / (n - 1), the arc length between consecutive samples
  double tolerance = 0;  ///< the tolerance asked for
};

/// n points equally spaced along the curve: the arc length from params[i] to params[i + 1]
/// is within `tolerance` of length / (n - 1) for every i, both ends at the domain's ends.
/// The budget: the length within tolerance / 8, each sample's arc-length position within
/// 3 tolerance / 8 of i * spacing (tolerance / 8 of quadrature, tolerance / 8 of root
/// finding), so that a spacing misses by at most 3/4 tolerance + the length's error /
/// (n - 1). The quadrature errors are arc_length's estimates (conservative for smooth
/// speeds; every knot span is integrated alone, so kinks at knots do not spoil them).
/// The root is found in the knot span that holds it by bisection steered by Newton's step,
/// so a vanishing speed (a cusp, coincident poles) slows it but cannot stop it.
/// Throws unless n >= 2 and tolerance is finite and > 0.
template <int D>
ArcLengthSamples<D> arc_length_samples(const BSpline<D>& curve, std::size_t n,
                                       double tolerance = default_length_tolerance);

}  // namespace castel
