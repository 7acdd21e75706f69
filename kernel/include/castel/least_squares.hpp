// Banded linear systems, the shape of every B-spline fitting system: a row touches at most
// degree + 1 consecutive poles, so interpolation matrices and least-squares collocation
// matrices have a few diagonals only (The NURBS Book §9.2.1, §9.4.1).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace castel {

/// An n x n matrix whose entries (i, j) vanish unless -upper <= i - j <= lower. Stored row
/// by row in one array, each row with room for the fill-in of partial pivoting (columns
/// i - lower .. i + lower + upper), so memory is n (2 lower + upper + 1) doubles.
class BandedMatrix {
 public:
  BandedMatrix(std::size_t n, std::size_t lower, std::size_t upper);

  std::size_t size() const { return n_; }
  std::size_t lower() const { return lower_; }
  std::size_t upper() const { return upper_; }

  /// Entry (i, j); i - j must lie in [-upper, lower] (throws castel::Error otherwise).
  double& at(std::size_t i, std::size_t j);
  double at(std::size_t i, std::size_t j) const;

 private:
  friend void solve_banded_in_place(BandedMatrix&, std::span<double>, std::size_t);
  double& raw(std::size_t i, std::size_t j) { return band_[i * width_ + lower_ + j - i]; }

  std::size_t n_, lower_, upper_, width_;
  std::vector<double> band_;
};

/// Solves A X = B (B is n x m) by Gaussian elimination with partial pivoting inside the
/// band (LAPACK dgbtf2's scheme): O(n lower (lower + upper)) work. Throws castel::Error when
/// A is singular to working precision (a pivot at or below n * eps times the largest entry).
std::vector<std::vector<double>> solve_banded(BandedMatrix a, std::vector<std::vector<double>> b);

/// The same solve without allocating: b holds B row by row (entry (i, c) at b[i m + c],
/// b.size() == n m) and is overwritten by X; a is overwritten by its elimination. The
/// arithmetic is solve_banded's, operation for operation, so X is bit for bit the same.
void solve_banded_in_place(BandedMatrix& a, std::span<double> b, std::size_t m);

/// Linear least squares min |A X - B| (Frobenius norm) for A with `columns` columns whose
/// rows each have their nonzero entries in `width` consecutive columns, B with rhs_columns
/// columns. Each added row is folded by Givens rotations into an upper triangular R of
/// bandwidth `width` (sequential banded accumulation, Lawson and Hanson 1974, "Solving Least
/// Squares Problems", ch. 27), so the work is O(width^2) per row when rows come in order of
/// their first column and memory is O(columns width), whatever the number of rows. A is
/// never squared as in the normal equations A^T A: the error follows cond(A), not cond(A)^2.
class BandedLeastSquares {
 public:
  BandedLeastSquares(std::size_t columns, std::size_t width, std::size_t rhs_columns);

  /// The row with A(r, first + j) = values[j] (at most `width` values, inside the columns)
  /// and B(r, .) = rhs.
  void add_row(std::size_t first, const std::vector<double>& values, const std::vector<double>& rhs);

  /// X, columns x rhs_columns, by back substitution in R (A = Q R). Backward stable: X is
  /// the exact solution for A and B changed by O(eps) relatively, so the residual is that of
  /// the best X up to about eps |R| |X|; X itself may be off by up to cond(A) eps. Throws
  /// castel::Error when A is singular to working precision: a column with |R(j, j)| <= k_j
  /// eps |A e_j| (k_j the rows touching column j, whose rotations' rounding can make it
  /// dependent on the columns before it), or eps |R|_inf |X|_max > |Q^T B|_max (the rounding
  /// then exceeds the data: no digit of the fit is known).
  std::vector<std::vector<double>> solve() const;

 private:
  std::vector<double> triangular_solve(std::vector<double> y) const;

  std::size_t n_, width_, m_;
  std::vector<double> r_;      // R(j, j + c) at j * width + c
  std::vector<double> qtb_;    // Q^T B, first n rows, at j * m + c
  std::vector<double> norm2_;  // |A e_j|^2
  std::vector<std::size_t> touching_;
  std::vector<double> row_, rhs_;  // the row being folded in
};

}  // namespace castel
