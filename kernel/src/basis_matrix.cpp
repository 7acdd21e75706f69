#include "castel/basis_matrix.hpp"

#include <utility>
#include <vector>

#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

using IntMatrix4 = std::array<std::array<int, 4>, 4>;

Matrix4 scaled(const IntMatrix4& entries, int divisor) {
  Matrix4 m;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) m[i][j] = Fraction(entries[i][j], divisor);
  return m;
}

template <int D>
void check_geometry(const std::array<Vec<D>, 4>& geometry) {
  for (std::size_t i = 0; i < 4; ++i) check_finite(geometry[i], fmt_index("geometry", i));
}

}  // namespace

const char* to_string(CubicBasis basis) {
  switch (basis) {
    case CubicBasis::power: return "power";
    case CubicBasis::bezier: return "bezier";
    case CubicBasis::hermite: return "hermite";
    case CubicBasis::bspline: return "bspline";
    case CubicBasis::catmull_rom: return "catmull_rom";
  }
  return "power";
}

CubicBasis parse_cubic_basis(const std::string& name) {
  for (CubicBasis b : {CubicBasis::power, CubicBasis::bezier, CubicBasis::hermite,
                       CubicBasis::bspline, CubicBasis::catmull_rom})
    if (name == to_string(b)) return b;
  throw Error("cubic basis '" + name +
              "' is not one of power, bezier, hermite, bspline, catmull_rom");
}

Matrix4 identity() {
  Matrix4 m;
  for (std::size_t i = 0; i < 4; ++i) m[i][i] = 1;
  return m;
}

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 c;
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      for (std::size_t k = 0; k < 4; ++k) c[i][j] += a[i][k] * b[k][j];
  return c;
}

Matrix4 inverse(const Matrix4& m) {
  // Gauss–Jordan on [m | I]. Arithmetic is exact, so any non-zero pivot will do.
  Matrix4 a = m, inv = identity();
  for (std::size_t col = 0; col < 4; ++col) {
    std::size_t pivot = col;
    while (pivot < 4 && a[pivot][col].is_zero()) ++pivot;
    if (pivot == 4)
      throw Error("matrix is singular: no pivot in column " + std::to_string(col));
    std::swap(a[pivot], a[col]);
    std::swap(inv[pivot], inv[col]);
    const Fraction p = a[col][col];
    for (std::size_t j = 0; j < 4; ++j) {
      a[col][j] /= p;
      inv[col][j] /= p;
    }
    for (std::size_t i = 0; i < 4; ++i) {
      if (i == col || a[i][col].is_zero()) continue;
      const Fraction f = a[i][col];
      for (std::size_t j = 0; j < 4; ++j) {
        a[i][j] -= f * a[col][j];
        inv[i][j] -= f * inv[col][j];
      }
    }
  }
  return inv;
}

Matrix4d to_double(const Matrix4& m) {
  Matrix4d d{};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j) d[i][j] = m[i][j].to_double();
  return d;
}

Matrix4 basis_matrix(CubicBasis basis) {
  switch (basis) {
    case CubicBasis::power: return identity();
    case CubicBasis::bezier:  // M_B: the Bernstein polynomials (1-t)^3, 3t(1-t)^2, ... expanded
      return scaled({{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 3, 0, 0}, {1, 0, 0, 0}}}, 1);
    case CubicBasis::hermite:  // M_H: the inverse of hermite_constraint_matrix()
      return scaled({{{2, -2, 1, 1}, {-3, 3, -2, -1}, {0, 0, 1, 0}, {1, 0, 0, 0}}}, 1);
    case CubicBasis::bspline:  // M_S: one span of the uniform cubic B-spline
      return scaled({{{-1, 3, -3, 1}, {3, -6, 3, 0}, {-3, 0, 3, 0}, {1, 4, 1, 0}}}, 6);
    case CubicBasis::catmull_rom:  // M_CR: P'(0) = (P_{k+1} - P_{k-1}) / 2, likewise at 1
      return scaled({{{-1, 3, -3, 1}, {2, -5, 4, -1}, {-1, 0, 1, 0}, {0, 2, 0, 0}}}, 2);
  }
  throw Error("basis_matrix: unknown CubicBasis " + std::to_string(static_cast<int>(basis)));
}

Matrix4 hermite_constraint_matrix() {
  return scaled({{{0, 0, 0, 1}, {1, 1, 1, 1}, {0, 0, 1, 0}, {3, 2, 1, 0}}}, 1);
}

Matrix4 conversion_matrix(CubicBasis from, CubicBasis to) {
  return multiply(inverse(basis_matrix(to)), basis_matrix(from));
}

std::array<double, 4> cubic_blending(CubicBasis basis, double t) {
  // Column j of [t^3 t^2 t 1] M is the cubic with coefficients M[0][j] .. M[3][j]: Horner.
  const Matrix4d m = to_double(basis_matrix(basis));
  std::array<double, 4> b{};
  for (std::size_t j = 0; j < 4; ++j) b[j] = ((m[0][j] * t + m[1][j]) * t + m[2][j]) * t + m[3][j];
  return b;
}

template <int D>
std::array<Vec<D>, 4> convert_cubic(const std::array<Vec<D>, 4>& geometry, CubicBasis from,
                                    CubicBasis to) {
  check_geometry(geometry);
  if (from == to) return geometry;
  const Matrix4d c = to_double(conversion_matrix(from, to));
  std::array<Vec<D>, 4> out{};
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = 0; j < 4; ++j)
      if (c[i][j] != 0) out[i] += c[i][j] * geometry[j];
  return out;
}

template <int D>
Vec<D> evaluate_cubic(const std::array<Vec<D>, 4>& geometry, CubicBasis basis, double t,
                      Extrapolation policy) {
  check_geometry(geometry);
  const std::array<double, 4> b = cubic_blending(basis, apply_extrapolation(t, 0, 1, policy));
  Vec<D> p{};
  for (std::size_t j = 0; j < 4; ++j) p += b[j] * geometry[j];
  return p;
}

template <int D>
Bezier<D> to_bezier(const std::array<Vec<D>, 4>& geometry, CubicBasis basis) {
  const std::array<Vec<D>, 4> poles = convert_cubic(geometry, basis, CubicBasis::bezier);
  return Bezier<D>(std::vector<Vec<D>>(poles.begin(), poles.end()));
}

template std::array<Vec<2>, 4> convert_cubic<2>(const std::array<Vec<2>, 4>&, CubicBasis,
                                                CubicBasis);
template std::array<Vec<3>, 4> convert_cubic<3>(const std::array<Vec<3>, 4>&, CubicBasis,
                                                CubicBasis);
template Vec<2> evaluate_cubic<2>(const std::array<Vec<2>, 4>&, CubicBasis, double,
                                  Extrapolation);
template Vec<3> evaluate_cubic<3>(const std::array<Vec<3>, 4>&, CubicBasis, double,
                                  Extrapolation);
template Bezier<2> to_bezier<2>(const std::array<Vec<2>, 4>&, CubicBasis);
template Bezier<3> to_bezier<3>(const std::array<Vec<3>, 4>&, CubicBasis);

}  // namespace castel
