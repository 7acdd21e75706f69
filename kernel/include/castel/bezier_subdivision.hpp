// Subdivision of Bézier curves by de Casteljau's algorithm: exact up to rounding, the two
// halves reproduce the curve (Farin, "Curves and Surfaces for CAGD", §4.6).
#pragma once

#include <utility>

#include "castel/bezier.hpp"

namespace castel {

/// The pieces over [0, t] and [t, 1], each reparametrised to [0, 1]. 0 < t < 1.
template <int D>
std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>& curve, double t);

/// The piece over [t0, t1], reparametrised to [0, 1]. 0 <= t0 < t1 <= 1.
template <int D>
Bezier<D> segment(const Bezier<D>& curve, double t0, double t1);

}  // namespace castel
