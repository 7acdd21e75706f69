// B-spline curves (NURBS when weighted) in 2D and 3D: degree, flat knot vector, poles,
// optional weights. The canonical form of every composite curve in castel.
//
// Knots are flat and non-decreasing, of length poles + degree + 1, each value of
// multiplicity at most degree + 1 (inside the domain, degree + 1 is a break: the curve may
// jump there). The domain is [knots[degree], knots[poles]]. A periodic curve is stored
// unwrapped: its last `degree` poles repeat its first ones and its knot intervals repeat
// with the period knots[poles] - knots[degree]; with Extrapolation::extend parameters
// outside the period wrap around, with error they are refused, with clamp clamped.
#pragma once

#include <span>
#include <vector>

#include "castel/curve.hpp"
#include "castel/extrapolation.hpp"
#include "castel/vec.hpp"

namespace castel {

/// Which one-sided limit to take at a knot. Inside a knot span both sides agree.
enum class Side { left, right };

template <int D>
class BSpline {
 public:
  using point_type = Vec<D>;
  static constexpr int dimension = D;

  /// Validates everything (degree >= 1, counts, finite values, non-decreasing knots,
  /// multiplicities <= degree + 1, weights > 0,
  /// periodic structure) and says what is wrong and where.
  BSpline(int degree, std::vector<double> knots, std::vector<Vec<D>> poles,
          std::vector<double> weights = {}, bool periodic = false);

  int degree() const { return degree_; }
  const std::vector<double>& knots() const { return knots_; }
  const std::vector<Vec<D>>& poles() const { return poles_; }
  const std::vector<double>& weights() const { return weights_; }
  bool is_rational() const { return !weights_.empty(); }
  bool is_periodic() const { return periodic_; }
  double weight(int i) const { return weights_.empty() ? 1.0 : weights_[static_cast<std::size_t>(i)]; }
  int pole_count() const { return static_cast<int>(poles_.size()); }
  Domain domain() const;

  /// The span index i with knots[i] <= t < knots[i+1] (Side::right) or
  /// knots[i] < t <= knots[i+1] (Side::left), kept within [degree, poles - 1]
  /// (The NURBS Book A2.1, by binary search). t must be finite.
  int find_span(double t, Side side = Side::right) const;

  /// The parameter evaluation uses for t under `policy`: t inside the domain, else clamped,
  /// kept (extend) or wrapped into the period (a periodic curve with extend); error throws.
  double parameter(double t, Extrapolation policy) const;

  /// The point at t, as derivatives(t, 0); at a knot of multiplicity >= degree, the pole the
  /// curve passes through there, exactly.
  Vec<D> evaluate(double t, Extrapolation policy = Extrapolation::error,
                  Side side = Side::right) const;

  /// The point and the first k derivatives; at a knot, the one-sided limits from `side`.
  /// Compensated de Boor on Böhm's derivative poles, the quotient rule (A4.2) in
  /// double-double (compensated_de_boor.hpp): as if computed in twice the precision and
  /// rounded once, so half an ulp of each coordinate of the exact value unless that value is
  /// far smaller than its terms (high derivatives across short spans, coordinates that cancel
  /// to nearly 0), where the error is about eps^2 of the terms.
  std::vector<Vec<D>> derivatives(double t, int k, Extrapolation policy = Extrapolation::error,
                                  Side side = Side::right) const;

  /// The polynomial piece of knot span `span` (find_span) as compensated_derivatives takes
  /// it: the 2p knots around the span, its p + 1 poles, their weights (empty if polynomial).
  struct SpanPiece {
    std::span<const double> knots;
    std::span<const Vec<D>> poles;
    std::span<const double> weights;
  };
  SpanPiece span_piece(int span) const;

  /// The distinct interior knot values with their multiplicities (end knots excluded).
  std::vector<std::pair<double, int>> interior_knots() const;

 private:
  void derivatives_into(double t, Extrapolation policy, Side side, std::span<Vec<D>> out) const;
  double wrap(double t) const;

  int degree_;
  std::vector<double> knots_;
  std::vector<Vec<D>> poles_;
  std::vector<double> weights_;
  bool periodic_;
};

extern template class BSpline<2>;
extern template class BSpline<3>;

/// Basis functions N_{i-p..i, p} and their derivatives up to order k at t in span i
/// (The NURBS Book A2.3): result[j][r] is the j-th derivative of N_{i-p+r, p}.
std::vector<std::vector<double>> basis_function_derivatives(int span, double t, int degree, int k,
                                                            const std::vector<double>& knots);

}  // namespace castel
