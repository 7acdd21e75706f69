// A certified bound on how far a Bézier curve strays from a chord: the distance from every
// point of the curve over a parameter range to the segment [A, B], bounded above from its
// control points, tightly enough to tessellate with close to the fewest points.
//
// With c the unit chord, each control point splits into s_i = (Q_i - A).c along the chord and
// W_i = (Q_i - A) - s_i c across it. The curve's distance to the segment is at most
// sqrt(across^2 + beyond^2), where beyond is how far the s_i leave [0, |B - A|] (convex hull)
// and across bounds |W(u)|, W(u) = N(u) / w(u) with N = sum w_i W_i B_i. N is split exactly
// into its chord-end interpolant and u (1 - u) G(u), G of degree n - 2 (the error of linear
// interpolation in Bernstein form), so across <= max over u of
// ((1 - u) |N_0| + u |N_n| + u (1 - u) max |G_j|) / ((1 - u) w_0 + u w_n + u (1 - u) min H_j),
// H the same split of the weights; the maximum of that ratio of quadratics is found in
// closed form. The bound is exact for a parabola's and a circular arc's sagitta and tends
// to the true deviation as the range shrinks. Two more terms can only lower it: the triangle
// inequality on N's coefficients less the interpolant's, over each quarter of [0, 1] (de
// Casteljau), and for a polynomial cubic the planar split of those coefficients along one
// direction, whose maximum is a quadratic's root (exact for a planar cubic, inflections
// included). The convex-hull bounds (max |W_i| across, the farthest pole from the segment
// overall) are kept where they are smaller or the denominator is not positive. Rounding: the
// bound adds 8 (n + 2) eps times the largest coordinate, which covers the subdivision and
// the arithmetic here.
#pragma once

#include <span>
#include <vector>

#include "castel/bezier.hpp"

namespace castel {

/// The homogeneous control points (w P, w) of the Bézier curve `h` restricted to
/// [u0, u1] ⊂ [0, 1] (de Casteljau twice), reparametrised over [0, 1].
template <int D>
std::vector<Vec<D + 1>> restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1);

/// The same into `out` (resized; its storage reused, for loops that restrict many times).
template <int D>
void restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1, std::vector<Vec<D + 1>>& out);

/// The same into `out`, of h's size.
template <int D>
void restrict_homogeneous(std::span<const Vec<D + 1>> h, double u0, double u1, std::span<Vec<D + 1>> out);

/// h split at u ∈ (0, 1] (de Casteljau): `left` gets h restricted to [0, u], bit for bit
/// what restrict_homogeneous(h, 0, u) gives, `right` h restricted to [u, 1]; both of h's size.
template <int D>
void split_homogeneous(std::span<const Vec<D + 1>> h, double u, std::span<Vec<D + 1>> left,
                       std::span<Vec<D + 1>> right);

/// The segment [A, B] with its unit direction and length worked out once, for the bounds of
/// several curves against one chord (a tessellation trial's parts, one per piece it crosses):
/// the bounds are those of the overloads taking A and B, to the bit.
template <int D>
struct Chord {
  Chord(const Vec<D>& A, const Vec<D>& B);
  Vec<D> A, B;
  Vec<D> c;           // (B - A) / |B - A|, or B - A where that has no length
  double length;      // |B - A|
  double coordinate;  // the largest |coordinate| of A and B
};

/// The certified bound of the header's comment for the curve with homogeneous control points
/// `h` (all of it) and the segment [A, B].
template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B);

/// The same, tightened where it is above `refine_above`: the curve halved (de Casteljau at
/// 1/2) and the larger of the halves' bounds taken, down to `depth` halvings. The truth is
/// the larger of the halves' truths, so this is a bound too; it converges to the truth as
/// the pieces shrink, where the hull terms of a long or unevenly parametrised piece (a high
/// degree curve whose poles run past the chord's ends) are loose.
template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B, double refine_above,
                             int depth);

/// The same against a chord set up once.
template <int D>
double chord_deviation_bound(std::span<const Vec<D + 1>> h, const Chord<D>& chord, double refine_above, int depth);

/// An upper bound on the chord_deviation_bound overloads above, at a fraction of their
/// cost: the farthest control point's distance to the segment (the convex hull) plus the
/// same rounding allowance, computed by the same operations, so never below them; infinity
/// for a chord of (nearly) no length. A maximum over several parts need not bound a part
/// whose hull bound is no larger than the maximum so far.
template <int D>
double chord_hull_bound(std::span<const Vec<D + 1>> h, const Vec<D>& A, const Vec<D>& B);

/// The same against a chord set up once.
template <int D>
double chord_hull_bound(std::span<const Vec<D + 1>> h, const Chord<D>& chord);

/// The same for `curve` over [u0, u1].
template <int D>
double chord_deviation_bound(const Bezier<D>& curve, double u0, double u1, const Vec<D>& A, const Vec<D>& B);

}  // namespace castel
