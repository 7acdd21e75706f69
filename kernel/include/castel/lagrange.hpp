// Polynomial interpolation of points Vec<D> at parameters (nodes): the barycentric
// Lagrange interpolant (Berrut & Trefethen 2004, "Barycentric Lagrange Interpolation",
// SIAM Review 46(3)), the Newton form, Neville's scheme, Chebyshev nodes, and the
// conversion to a single Bezier curve, which reports the error it introduces.
//
// Nodes need not be sorted; they must be finite and pairwise distinct. The interpolant of
// n + 1 nodes has degree <= n; its domain is [min node, max node].
#pragma once

#include <string>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/curve.hpp"
#include "castel/extrapolation.hpp"
#include "castel/vec.hpp"

namespace castel {

template <int D>
class Lagrange {
 public:
  using point_type = Vec<D>;
  static constexpr int dimension = D;

  /// Validates: at least 2 nodes, one value per node, finite nodes and values, pairwise
  /// distinct nodes (`nodes[3] = 0.5 duplicates nodes[1]`).
  Lagrange(std::vector<double> nodes, std::vector<Vec<D>> values);

  /// The polynomial degree bound n = nodes - 1.
  int degree() const { return static_cast<int>(nodes_.size()) - 1; }
  const std::vector<double>& nodes() const { return nodes_; }
  const std::vector<Vec<D>>& values() const { return values_; }
  /// w_j = 1 / prod_{k != j} (x_j - x_k), times the common factor ((b - a) / 4)^n of the
  /// capacity scaling; common factors cancel in every formula that uses them.
  const std::vector<double>& weights() const { return weights_; }
  Domain domain() const { return {first_, last_}; }

  /// True when t is outside the domain (or NaN): evaluating there extrapolates.
  bool extrapolates(double t) const { return !domain().contains(t); }

  /// p(t). Exactly values()[i] at t == nodes()[i]. Error about (5n + 5) eps Lambda_n
  /// max |values| (Higham 2004, "The numerical stability of barycentric Lagrange
  /// interpolation"), Lambda_n the nodes' Lebesgue constant: small for Chebyshev nodes
  /// (below 2/pi log(n + 1) + 1), about 2^n / (e n log n) for equispaced ones.
  Vec<D> evaluate(double t, Extrapolation policy = Extrapolation::error) const;

  /// d[0] = p(t), d[m] = p^(m)(t) for m = 1..k; d[m] = 0 exactly for m > degree().
  /// The m-th derivative's error is about eps sum_j |l_j^(m)(t) y_j|, its conditioning, with
  /// no tighter a-priori bound: on 12 jittered nodes 1.4e-13, 4e-12, 1.4e-10 of the scale for
  /// m = 1, 2, 3 (test_lagrange); on badly spread nodes far more (a cluster in [-26, 58] and a
  /// node at 4080: the first derivative right to 1e-2, the third 20 times off).
  std::vector<Vec<D>> derivatives(double t, int k,
                                  Extrapolation policy = Extrapolation::error) const;

 private:
  std::size_t nearest_node(double t) const;
  std::vector<double> scaled_lambdas(double t, std::size_t nearest) const;
  double normaliser(double t, std::size_t nearest, const std::vector<double>& mu) const;

  std::vector<double> nodes_;
  std::vector<Vec<D>> values_;
  std::vector<double> weights_;
  // Below this distance from node i, the divided differences at x_i come from the weights'
  // identity rather than from dividing by t - x_i (see lagrange.cpp).
  std::vector<double> identity_radius_;
  double first_ = 0;
  double last_ = 1;
};

extern template class Lagrange<2>;
extern template class Lagrange<3>;

/// p(t) = c_0 + c_1 (t - x_0) + ... + c_n (t - x_0)...(t - x_{n-1}), c_k = y[x_0, ..., x_k].
template <int D>
struct NewtonForm {
  std::vector<double> nodes;
  std::vector<Vec<D>> coefficients;
  /// Horner's scheme in the nested form; t must be finite. No domain: it is a polynomial.
  Vec<D> evaluate(double t) const;
};

/// The divided differences of the data, in the order given. Same validation as Lagrange.
template <int D>
NewtonForm<D> newton_form(const std::vector<double>& nodes, const std::vector<Vec<D>>& values);

/// p(t) by Neville's scheme of repeated linear interpolation. Same validation as Lagrange.
template <int D>
Vec<D> neville(const std::vector<double>& nodes, const std::vector<Vec<D>>& values, double t);

extern template struct NewtonForm<2>;
extern template struct NewtonForm<3>;
extern template NewtonForm<2> newton_form<2>(const std::vector<double>&,
                                             const std::vector<Vec<2>>&);
extern template NewtonForm<3> newton_form<3>(const std::vector<double>&,
                                             const std::vector<Vec<3>>&);
extern template Vec<2> neville<2>(const std::vector<double>&, const std::vector<Vec<2>>&, double);
extern template Vec<3> neville<3>(const std::vector<double>&, const std::vector<Vec<3>>&, double);

/// Chebyshev points of the first kind (roots of T_count) or of the second kind (extrema of
/// T_{count-1}, including a and b exactly), on [a, b], in increasing order.
enum class ChebyshevKind { first, second };

std::vector<double> chebyshev_nodes(int count, double a, double b,
                                    ChebyshevKind kind = ChebyshevKind::first);

/// The interpolant as one Bezier curve of degree n in u in [0, 1], t = a + u (b - a), and
/// the error of that conversion, measured and never hidden. Method: the Newton form (nodes
/// in Leja order), then Horner's scheme in the Bernstein basis. The Bernstein form of a
/// high-degree interpolant is itself ill-conditioned (41 equispaced nodes of data in
/// [-1, 1] give poles near 1e15), so expect `ill_conditioned` beyond degree ~20.
template <int D>
struct LagrangeToBezier {
  Bezier<D> curve;
  double domain_first = 0;
  double domain_last = 1;
  /// max_j |curve(u_j) - y_j| over the nodes.
  double max_node_error = 0;
  /// max |curve(u) - p(t(u))| over 20 n + 1 evenly spaced u and the nodes.
  double max_sampled_error = 0;
  /// max_sampled_error over the diagonal of the values' bounding box (1 if that is 0).
  double relative_error = 0;
  /// relative_error > 1e-10; then `warning` says so in a sentence, else it is empty.
  bool ill_conditioned = false;
  std::string warning;
};

template <int D>
LagrangeToBezier<D> to_bezier(const Lagrange<D>& interpolant);

extern template LagrangeToBezier<2> to_bezier<2>(const Lagrange<2>&);
extern template LagrangeToBezier<3> to_bezier<3>(const Lagrange<3>&);

}  // namespace castel
