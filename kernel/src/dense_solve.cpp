#include "castel/dense_solve.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "castel/error.hpp"

namespace castel {

std::vector<std::vector<double>> solve_dense(std::vector<std::vector<double>> a,
                                             std::vector<std::vector<double>> b) {
  const std::size_t n = a.size();
  if (b.size() != n) throw Error("solve_dense: right-hand side has the wrong number of rows");
  const std::size_t m = n ? b[0].size() : 0;
  double scale = 0;
  for (const auto& row : a)
    for (double v : row) scale = std::fmax(scale, std::fabs(v));
  const double tiny = std::fmax(1e-300, scale * static_cast<double>(n) *
                                             std::numeric_limits<double>::epsilon());
  for (std::size_t col = 0; col < n; ++col) {
    std::size_t piv = col;
    for (std::size_t r = col + 1; r < n; ++r)
      if (std::fabs(a[r][col]) > std::fabs(a[piv][col])) piv = r;
    if (!(std::fabs(a[piv][col]) > tiny))
      throw Error("solve_dense: the system is singular to working precision (column " +
                  std::to_string(col) + ")");
    std::swap(a[piv], a[col]);
    std::swap(b[piv], b[col]);
    for (std::size_t r = col + 1; r < n; ++r) {
      const double f = a[r][col] / a[col][col];
      if (f == 0) continue;
      for (std::size_t c = col; c < n; ++c) a[r][c] -= f * a[col][c];
      for (std::size_t c = 0; c < m; ++c) b[r][c] -= f * b[col][c];
    }
  }
  for (std::size_t r = n; r-- > 0;) {
    for (std::size_t c = 0; c < m; ++c) {
      double s = b[r][c];
      for (std::size_t k = r + 1; k < n; ++k) s -= a[r][k] * b[k][c];
      b[r][c] = s / a[r][r];
    }
  }
  return b;
}

}  // namespace castel
