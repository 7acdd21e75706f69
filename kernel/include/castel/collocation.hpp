// B-spline collocation: the rows "k-th derivative of C at t" of the linear systems that fit
// poles to data (The NURBS Book §9.2.1, eq. 9.2). Shared by interpolation, natural cubic
// splines and least-squares approximation.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/least_squares.hpp"

namespace castel {

/// The k-th derivatives N_{first..first+p}^(k)(t) of the degree + 1 basis functions that
/// may not vanish at t: all others vanish there (The NURBS Book eq. 2.3).
struct CollocationRow {
  std::size_t first = 0;
  std::vector<double> values;
};

/// The NURBS Book A2.3 on a workspace sized once for the degree, so that a fitting system
/// of many rows allocates nothing per row; basis_function_derivatives (bspline.hpp) is this.
class BasisFunctionDerivatives {
 public:
  BasisFunctionDerivatives(int degree, int max_derivative);

  int degree() const { return p_; }
  int max_derivative() const { return max_derivative_; }

  /// out[r] = N_{span-p+r, p}^(k)(t), r = 0..p, for 0 <= k <= max_derivative (0 above the
  /// degree); out.size() must be degree + 1. span as BSpline::find_span returns it.
  void evaluate(int span, double t, int k, const std::vector<double>& knots, std::span<double> out);

  /// Every order 0..k: out[j (degree + 1) + r] = N_{span-p+r, p}^(j)(t); out.size() must be
  /// (k + 1)(degree + 1).
  void all(int span, double t, int k, const std::vector<double>& knots, std::span<double> out);

 private:
  void triangle(int span, double t, const std::vector<double>& knots);
  void check(int k, std::size_t values, std::size_t rows) const;

  int p_, max_derivative_;
  std::vector<double> ndu_;          // (p + 1)^2: basis functions and knot differences
  std::vector<double> a_;            // 2 (p + 1): the two rows of A2.3's coefficients
  std::vector<double> ders_;         // (max_derivative + 1)(p + 1): evaluate's orders
  std::vector<double> left_, right_;
};

/// Collocation rows in one array: row i's degree + 1 values at values()[i (degree + 1)..],
/// its first column at first(i).
class CollocationRows {
 public:
  /// Room for `expected_rows` rows (more may be added); derivatives up to max_derivative.
  CollocationRows(int degree, int max_derivative = 0, std::size_t expected_rows = 0);

  /// Appends the row at t of the B-spline space of `shape` (its degree and knots; its poles
  /// are not used), from the knot span on `side` (The NURBS Book A2.1, A2.3).
  template <int D>
  void add(const BSpline<D>& shape, double t, int derivative = 0, Side side = Side::right);

  std::size_t size() const { return first_.size(); }
  std::size_t width() const { return width_; }
  std::size_t first(std::size_t i) const { return first_[i]; }
  std::span<const double> values(std::size_t i) const {
    return {values_.data() + i * width_, width_};
  }

 private:
  std::size_t width_;
  std::vector<std::size_t> first_;
  std::vector<double> values_;
  BasisFunctionDerivatives basis_;
};

/// The row at t of the B-spline space of `shape` (its degree and knots; its poles are not
/// used), from the knot span on `side` (The NURBS Book A2.1, A2.3).
template <int D>
CollocationRow collocation_row(const BSpline<D>& shape, double t, int derivative = 0,
                               Side side = Side::right);

/// The square matrix whose row row_order[i] is rows[i], entry j of that row in column
/// column_order[(rows[i].first + j) % unknowns] (pole indices taken modulo `unknowns`, for a
/// periodic curve; empty orders are the identity). The band is the narrowest that holds
/// the nonzero entries; entries landing on the same place add.
BandedMatrix collocation_matrix(const std::vector<CollocationRow>& rows, std::size_t unknowns,
                                const std::vector<std::size_t>& row_order = {},
                                const std::vector<std::size_t>& column_order = {});

/// The same matrix from rows in one array: rows.first(i) and rows.values(i) for rows[i].
BandedMatrix collocation_matrix(const CollocationRows& rows, std::size_t unknowns,
                                const std::vector<std::size_t>& row_order = {},
                                const std::vector<std::size_t>& column_order = {});

}  // namespace castel
