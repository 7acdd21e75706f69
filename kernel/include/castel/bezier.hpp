// Bézier curves of any degree >= 1 in 2D and 3D, polynomial or rational.
//
// Poles and weights are kept apart; homogeneous() gives the weight-premultiplied view for
// those who ask for it. The parameter domain is [0, 1].
#pragma once

#include <vector>

#include "castel/curve.hpp"
#include "castel/extrapolation.hpp"
#include "castel/vec.hpp"

namespace castel {

template <int D>
class Bezier {
 public:
  using point_type = Vec<D>;
  static constexpr int dimension = D;

  /// Validates: at least 2 poles, finite coordinates, and either no weights or one finite
  /// weight > 0 per pole. Weights all equal to 1 are kept (the curve stays "rational" in
  /// form, as the caller wrote it); pass none for a polynomial curve.
  explicit Bezier(std::vector<Vec<D>> poles, std::vector<double> weights = {});

  int degree() const { return static_cast<int>(poles_.size()) - 1; }
  const std::vector<Vec<D>>& poles() const { return poles_; }
  /// Empty for a polynomial curve.
  const std::vector<double>& weights() const { return weights_; }
  bool is_rational() const { return !weights_.empty(); }
  double weight(int i) const { return weights_.empty() ? 1.0 : weights_[static_cast<std::size_t>(i)]; }
  Domain domain() const { return {0.0, 1.0}; }

  /// The homogeneous poles (w P, w), for rational algorithms.
  std::vector<Vec<D + 1>> homogeneous() const;
  static Bezier from_homogeneous(const std::vector<Vec<D + 1>>& h);

  /// C(t) by de Casteljau's algorithm (on homogeneous points when rational), compensated
  /// (compensated_de_boor.hpp): as accurate as in twice the precision, then rounded once.
  /// At t = 0 and 1 it is the end pole exactly, whatever the weights.
  Vec<D> evaluate(double t, Extrapolation policy = Extrapolation::error) const;

  /// C(t) as the Bernstein sum in Horner-like form (nested multiplication in s = t/(1-t),
  /// or in (1-t)/t past t = 1/2): O(n) against de Casteljau's O(n^2), kept to cross-check it.
  Vec<D> evaluate_bernstein(double t, Extrapolation policy = Extrapolation::error) const;

  /// The point and the first k derivatives, d[0] .. d[k]: de Casteljau on the forward
  /// differences of the poles, on (w P, w) then The NURBS Book eq. 4.8 when rational,
  /// compensated and each coordinate rounded once, as BSpline::derivatives.
  std::vector<Vec<D>> derivatives(double t, int k,
                                  Extrapolation policy = Extrapolation::error) const;

  /// The derivative curve, of degree n - 1 with poles n (P[i+1] - P[i]). Polynomial only:
  /// the derivative of a rational curve is not a Bézier curve of the same kind.
  Bezier hodograph() const;

 private:
  std::vector<Vec<D>> poles_;
  std::vector<double> weights_;
};

extern template class Bezier<2>;
extern template class Bezier<3>;

/// The Bernstein polynomials B_{i,n}(t), i = 0..n, computed by the triangular scheme
/// (The NURBS Book A1.3); they sum to 1.
std::vector<double> bernstein_basis(int n, double t);

/// The binomial coefficient C(n, k) as a double; exact while it is below 2^53.
double binomial(int n, int k);

}  // namespace castel
