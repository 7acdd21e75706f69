#include "castel/least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

BandedMatrix::BandedMatrix(std::size_t n, std::size_t lower, std::size_t upper)
    : n_(n), lower_(lower), upper_(upper), width_(2 * lower + upper + 1), band_(n * width_, 0.0) {}

double& BandedMatrix::at(std::size_t i, std::size_t j) {
  if (i >= n_ || j >= n_ || i > j + lower_ || j > i + upper_)
    throw Error("BandedMatrix: entry (" + std::to_string(i) + ", " + std::to_string(j) +
                ") is outside the band");
  return raw(i, j);
}

double BandedMatrix::at(std::size_t i, std::size_t j) const {
  return const_cast<BandedMatrix*>(this)->at(i, j);
}

void solve_banded_in_place(BandedMatrix& a, std::span<double> b, std::size_t m) {
  const std::size_t n = a.n_, kl = a.lower_, ku = a.upper_ + a.lower_;  // ku: with fill-in
  if (b.size() != n * m)
    throw Error("solve_banded: right-hand side has " + std::to_string(b.size()) + " values, " +
                std::to_string(n) + " x " + std::to_string(m) + " are needed");
  double scale = 0;
  for (double v : a.band_) scale = std::fmax(scale, std::fabs(v));
  const double tiny =
      std::fmax(1e-300, scale * static_cast<double>(n) * std::numeric_limits<double>::epsilon());
  double* x = b.data();
  for (std::size_t col = 0; col < n; ++col) {
    const std::size_t last_row = std::min(n - 1, col + kl);
    const std::size_t last_col = std::min(n - 1, col + ku);
    std::size_t piv = col;
    for (std::size_t r = col + 1; r <= last_row; ++r)
      if (std::fabs(a.raw(r, col)) > std::fabs(a.raw(piv, col))) piv = r;
    if (!(std::fabs(a.raw(piv, col)) > tiny))
      throw Error("solve_banded: the system is singular to working precision (column " +
                  std::to_string(col) + ")");
    if (piv != col) {
      for (std::size_t c = col; c <= last_col; ++c) std::swap(a.raw(piv, c), a.raw(col, c));
      std::swap_ranges(x + piv * m, x + piv * m + m, x + col * m);
    }
    const double* pivot_row = &a.raw(col, col);  // columns col .. last_col, contiguous
    for (std::size_t r = col + 1; r <= last_row; ++r) {
      double* row = &a.raw(r, col);
      const double f = row[0] / pivot_row[0];
      if (f == 0) continue;
      for (std::size_t c = 1; c <= last_col - col; ++c) row[c] -= f * pivot_row[c];
      for (std::size_t c = 0; c < m; ++c) x[r * m + c] -= f * x[col * m + c];
    }
  }
  for (std::size_t r = n; r-- > 0;) {
    const std::size_t last_col = std::min(n - 1, r + ku);
    const double* row = &a.raw(r, r);
    for (std::size_t c = 0; c < m; ++c) {
      double s = x[r * m + c];
      for (std::size_t k = r + 1; k <= last_col; ++k) s -= row[k - r] * x[k * m + c];
      x[r * m + c] = s / row[0];
    }
  }
}

std::vector<std::vector<double>> solve_banded(BandedMatrix a, std::vector<std::vector<double>> b) {
  const std::size_t n = a.size();
  if (b.size() != n) throw Error("solve_banded: right-hand side has the wrong number of rows");
  const std::size_t m = n ? b[0].size() : 0;
  std::vector<double> flat(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    if (b[i].size() != m) throw Error("solve_banded: right-hand side rows differ in length");
    std::copy(b[i].begin(), b[i].end(), flat.begin() + static_cast<std::ptrdiff_t>(i * m));
  }
  solve_banded_in_place(a, flat, m);
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(flat.begin() + static_cast<std::ptrdiff_t>(i * m), m, b[i].begin());
  return b;
}

BandedLeastSquares::BandedLeastSquares(std::size_t columns, std::size_t width,
                                       std::size_t rhs_columns)
    : n_(columns),
      width_(width),
      m_(rhs_columns),
      r_(columns * width, 0.0),
      qtb_(columns * rhs_columns, 0.0),
      norm2_(columns, 0.0),
      touching_(columns, 0),
      row_(width),
      rhs_(rhs_columns) {
  if (width == 0) throw Error("BandedLeastSquares: width must be >= 1");
}

void BandedLeastSquares::add_row(std::size_t first, const std::vector<double>& values,
                                 const std::vector<double>& rhs) {
  if (values.size() > width_ || first + values.size() > n_)
    throw Error("BandedLeastSquares: row with columns " + std::to_string(first) + " .. " +
                std::to_string(first + values.size()) + " (exclusive) is outside the " +
                std::to_string(n_) + " columns or wider than " + std::to_string(width_));
  if (rhs.size() != m_) throw Error("BandedLeastSquares: right-hand side has the wrong size");
  std::fill(row_.begin(), row_.end(), 0.0);
  std::copy(values.begin(), values.end(), row_.begin());
  std::copy(rhs.begin(), rhs.end(), rhs_.begin());
  for (std::size_t c = 0; c < values.size(); ++c) {
    norm2_[first + c] += values[c] * values[c];
    if (values[c] != 0) ++touching_[first + c];
  }
  // row_[c] is the entry in column j + c; R's row j holds columns j .. j + width - 1.
  for (std::size_t j = first; j < n_; ++j) {
    double* r = &r_[j * width_];
    double* qtb = &qtb_[j * m_];
    if (row_[0] != 0) {
      if (r[0] == 0) {  // R's row j is still empty: the row becomes it
        std::copy(row_.begin(), row_.end(), r);
        std::copy(rhs_.begin(), rhs_.end(), qtb);
        return;
      }
      // The rotation that zeroes row_[0] against R(j, j).
      const double h = std::hypot(r[0], row_[0]), c = r[0] / h, s = row_[0] / h;
      r[0] = h;
      for (std::size_t k = 1; k < width_; ++k) {
        const double a = r[k], b = row_[k];
        r[k] = c * a + s * b;
        row_[k] = c * b - s * a;
      }
      for (std::size_t k = 0; k < m_; ++k) {
        const double a = qtb[k], b = rhs_[k];
        qtb[k] = c * a + s * b;
        rhs_[k] = c * b - s * a;
      }
    }
    // Shift to column j + 1; stop when nothing is left (the rest is residual).
    bool any = false;
    for (std::size_t k = 0; k + 1 < width_; ++k) any |= (row_[k] = row_[k + 1]) != 0;
    row_[width_ - 1] = 0;
    if (!any) return;
  }
}

// R^-1 y by back substitution.
std::vector<double> BandedLeastSquares::triangular_solve(std::vector<double> y) const {
  for (std::size_t j = n_; j-- > 0;) {
    for (std::size_t k = 1; k < width_ && j + k < n_; ++k) y[j] -= r_[j * width_ + k] * y[j + k];
    y[j] /= r_[j * width_];
  }
  return y;
}

std::vector<std::vector<double>> BandedLeastSquares::solve() const {
  const double eps = std::numeric_limits<double>::epsilon();
  double r_norm = 0, y_norm = 0, x_norm = 0;  // |R|_inf, |Q^T B|_max, |X|_max
  for (std::size_t j = 0; j < n_; ++j) {
    const double tiny = static_cast<double>(std::max<std::size_t>(touching_[j], 1)) * eps *
                        std::sqrt(norm2_[j]);
    if (!(std::fabs(r_[j * width_]) > tiny) || !(std::fabs(r_[j * width_]) > 1e-300))
      throw Error("BandedLeastSquares: the columns are dependent to working precision (column " +
                  std::to_string(j) + ")");
    double row_sum = 0;
    for (std::size_t k = 0; k < width_; ++k) row_sum += std::fabs(r_[j * width_ + k]);
    r_norm = std::fmax(r_norm, row_sum);
  }
  std::vector<std::vector<double>> x(n_, std::vector<double>(m_, 0.0));
  for (std::size_t c = 0; c < m_; ++c) {
    std::vector<double> y(n_);
    for (std::size_t j = 0; j < n_; ++j) y_norm = std::fmax(y_norm, std::fabs(y[j] = qtb_[j * m_ + c]));
    y = triangular_solve(std::move(y));
    for (std::size_t j = 0; j < n_; ++j) x_norm = std::fmax(x_norm, std::fabs(x[j][c] = y[j]));
  }
  // Backward stability gives R X = Q^T B up to about eps |R| |X|: when that exceeds
  // Q^T B itself, X has no correct digit (A is that ill-conditioned for this B).
  if (!std::isfinite(x_norm) || eps * r_norm * x_norm > y_norm)
    throw Error("BandedLeastSquares: the matrix is singular to working precision for this "
                "right-hand side (|X| = " + fmt_number(x_norm) + " against |Q^T B| = " +
                fmt_number(y_norm) + ")");
  return x;
}

}  // namespace castel
