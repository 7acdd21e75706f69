// Evaluation of a B-spline (or Bézier) curve at many parameters at once into the caller's
// buffer: the curve is cut once into pieces, each a polynomial in power form (Taylor
// coefficients at the piece's centre in the local parameter x = (t - centre) / radius,
// x in [-1, 1]; homogeneous (w P, w) for rational curves), and each run of parameters in
// one piece is evaluated by Horner's scheme in blocks of points that the compiler vectorises
// (plain SSE2 on any x86-64: no -march needed; the same loops built for AVX2 run where the
// CPU has it, chosen at run time, D0's with FMA where the compiler contracts (GCC at -O2
// and above): that changes its last bits now and then, not the bounds below; derivatives
// are the same bit for bit in both builds).
//
// Pieces: every non-empty knot span is split into m = ceil(p / 3) equal pieces. On a piece
// the terms |c_j x^j| then sum to at most (1 + 1/m)^p <= e^3 (below 14 for p <= 25) times
// the largest coordinate of the span's poles (its Bézier poles are convex combinations of
// them, and |c_j| <= C(p, j) m^-j of it), where one power form per span would let them
// grow like 3^p. The coefficients are the compensated derivatives at the centre
// (compensated_de_boor.hpp), rounded once.
//
// Accuracy (polynomial curves, D0): by Higham's bound for Horner (Accuracy and Stability
// of Numerical Algorithms, Thm 5.1), |error| <= (2p + 3) u 14 S with u = 2^-53 and S the
// largest |coordinate| of the span's poles; measured on random curves of degree 1..9 and
// 25, 2D and 3D, clamped, unclamped and periodic, knots of every multiplicity, at knots and
// an ulp either side (test_batch_evaluation): at most 0.97 ulp of S (eps S, eps = 2^-52).
// Derivatives 1..3 (each by Horner on its own coefficients, C(j + q, q) c_{j+q}, rounded
// once): measured at most 8.3 ulps of the derivative's largest |coordinate| over the
// curve (both builds: their derivatives are the same). Rational curves (weights in [0.5, 2]):
// the quotient adds a few u of the homogeneous value; measured 1.7 ulps of S. The test
// asserts 2, 4 and 16 on both builds. BSpline::evaluate is nearly correctly rounded; the
// batch is not, by these few ulps.
//
// Parameters: sorted runs walk the pieces forward; any other order finds each piece by a
// bucket table over the domain and a short branchless walk, then evaluates blocks of 8
// points each in its own piece, or, on a curve of at most 9 pieces (a Bézier curve up to
// degree 27), groups each chunk of 256 points by piece and evaluates the groups as runs;
// in the AVX2 build a curve of at most 4 pieces (a Bézier curve up to degree 12) takes
// blocks of 4 points instead, each lane's coefficients picked from the pieces' by a permute.
// Outside the domain the Extrapolation policy acts as in BSpline::evaluate (same errors, same messages); a
// parameter that stays outside (extend on a non-periodic curve) is evaluated by
// BSpline::derivatives itself, since the power form is only accurate for |x| <= 1.
#pragma once

#include <span>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/extrapolation.hpp"
#include "castel/vec.hpp"

namespace castel {

template <int D>
class BSplineEvaluator {
 public:
  /// Cuts the (already validated) curve into its pieces: O(spans p^3), once.
  explicit BSplineEvaluator(const BSpline<D>& curve);
  /// The Bézier curve over [0, 1], as the clamped B-spline to_bspline(curve).
  explicit BSplineEvaluator(const Bezier<D>& curve);

  const BSpline<D>& curve() const { return curve_; }
  int degree() const { return degree_; }
  /// The number of polynomial pieces (non-empty spans times m).
  int piece_count() const { return static_cast<int>(breaks_.size()) - 1; }

  /// out[i] = C(t[i]). out.size() must equal t.size(). At a knot, the limit from `side`.
  /// On an error (policy error, a parameter not finite) the points before the bad one are
  /// written and the rest of out is unspecified.
  void evaluate(std::span<const double> t, std::span<Vec<D>> out,
                Extrapolation policy = Extrapolation::error, Side side = Side::right) const;

  /// out[i (k + 1) + j] = C^(j)(t[i]), j = 0..k (k >= 0; orders above the degree are 0).
  /// out.size() must equal t.size() (k + 1).
  void derivatives(std::span<const double> t, int k, std::span<Vec<D>> out,
                   Extrapolation policy = Extrapolation::error, Side side = Side::right) const;

  /// One point by the same pieces: no allocation, no compensated arithmetic.
  Vec<D> evaluate(double t, Extrapolation policy = Extrapolation::error, Side side = Side::right) const;

 private:
  int locate(double t, Side side) const;
  int locate_from(double t, int hint, Side side) const;
  void locate_scattered(const double* t, Side side, int* piece) const;  // 8 points in the domain
  bool within(std::span<const double> t) const;                         // all in the domain
  static constexpr std::size_t few_pieces = 9;  // up to this, unsorted chunks are grouped
  template <class Kernel>
  void grouped(std::span<const double> t, std::span<Vec<D>> out, Vec<D>* scratch, Side side, Kernel&& kernel) const;
  template <class Kernel>
  void for_each_run(std::span<const double> t, bool sorted, std::size_t stride, std::span<Vec<D>> out,
                    Extrapolation policy, Side side, int k, Kernel&& kernel) const;

  BSpline<D> curve_;
  int degree_;
  bool rational_;
  int homogeneous_;                   // D, or D + 1 for a rational curve
  double first_, last_;               // the domain
  std::vector<double> breaks_;        // piece_count() + 1, strictly increasing
  std::vector<double> centres_, inverse_radii_;
  std::vector<double> coefficients_;  // piece, power j, coordinate: (p + 1) homogeneous_ per piece
  std::vector<double> derivative_coefficients_;  // per piece: coefficients_, then g_1..g_3's
  std::vector<double> lanes_;  // up to 4 pieces, AVX2 build: centres, inverse radii, each coefficient, 4 values each
  std::vector<int> bucket_first_;     // the piece holding each bucket's left end, and one more
  double bucket_scale_;               // buckets per unit of parameter
  std::vector<int> walk_start_;       // per bucket, a piece at or before any of its parameters'
  std::vector<double> walk_;          // breaks_[k + 1], then +inf: the branchless walk's steps
  std::vector<double> walk_lower_;    // -inf, then breaks_[k]: its check, with walk_
  int walk_steps_;
};

namespace detail {

/// Whether the batch kernels run their AVX2 build (FMA for D0; chosen once from the CPU; x86-64
/// with GCC or Clang) rather than the portable SSE2 one. Within either build sorted, unsorted
/// and single-point results are identical; between them points may differ in the last bits
/// (FMA), derivatives do not; both meet the accuracy bounds above.
bool batch_evaluation_avx2();
/// For tests: allows (where the CPU has it) or forbids the AVX2 build; returns whether it
/// now runs. Not thread-safe against concurrent evaluation.
bool set_batch_evaluation_avx2(bool allowed);

}  // namespace detail

extern template class BSplineEvaluator<2>;
extern template class BSplineEvaluator<3>;

}  // namespace castel
