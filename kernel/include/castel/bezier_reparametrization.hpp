// Reversal and reparametrisation of Bézier curves: the same point set, another parameter.
#pragma once

#include "castel/bezier.hpp"

namespace castel {

/// C(1 - t): the poles (and weights) in reverse order.
template <int D>
Bezier<D> reverse(const Bezier<D>& curve);

/// The rational (Möbius) reparametrisation t -> c t / (1 + (c - 1) t) of a rational Bézier
/// (Farin, "Curves and Surfaces for CAGD", §13.3): weights w_i become c^i w_i, poles stay.
/// The shape is unchanged; c > 0. A polynomial curve becomes rational unless c = 1.
template <int D>
Bezier<D> reparametrize(const Bezier<D>& curve, double c);

/// The standard form of a rational Bézier: end weights 1, by a Möbius reparametrisation
/// and a common scale. A polynomial curve is returned unchanged.
template <int D>
Bezier<D> standard_form(const Bezier<D>& curve);

}  // namespace castel
