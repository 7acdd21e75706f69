// Points and vectors of dimension D (2 or 3): a fixed array with the arithmetic the
// curve code needs and nothing more.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace castel {

template <int D>
struct Vec {
  static_assert(D >= 1 && D <= 4, "castel::Vec is for small dimensions");
  std::array<double, D> c{};

  static constexpr int dimension = D;

  constexpr double& operator[](std::size_t i) { return c[i]; }
  constexpr const double& operator[](std::size_t i) const { return c[i]; }

  constexpr Vec& operator+=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] += o.c[i];
    return *this;
  }
  constexpr Vec& operator-=(const Vec& o) {
    for (int i = 0; i < D; ++i) c[i] -= o.c[i];
    return *this;
  }
  constexpr Vec& operator*=(double s) {
    for (int i = 0; i < D; ++i) c[i] *= s;
    return *this;
  }
  constexpr Vec& operator/=(double s) {
    for (int i = 0; i < D; ++i) c[i] /= s;
    return *this;
  }
  friend constexpr Vec operator+(Vec a, const Vec& b) { return a += b; }
  friend constexpr Vec operator-(Vec a, const Vec& b) { return a -= b; }
  friend constexpr Vec operator-(Vec a) {
    for (int i = 0; i < D; ++i) a.c[i] = -a.c[i];
    return a;
  }
  friend constexpr Vec operator*(Vec a, double s) { return a *= s; }
  friend constexpr Vec operator*(double s, Vec a) { return a *= s; }
  friend constexpr Vec operator/(Vec a, double s) { return a /= s; }
  friend constexpr bool operator==(const Vec&, const Vec&) = default;
};

using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

template <int D>
constexpr double dot(const Vec<D>& a, const Vec<D>& b) {
  double s = 0;
  for (int i = 0; i < D; ++i) s += a[i] * b[i];
  return s;
}

template <int D>
double norm(const Vec<D>& a) {
  // hypot-like scaling is not needed for CAD magnitudes; keep it one sqrt.
  return std::sqrt(dot(a, a));
}

template <int D>
double distance(const Vec<D>& a, const Vec<D>& b) {
  return norm(a - b);
}

template <int D>
double max_abs(const Vec<D>& a) {
  // std::max, not std::fmax (a libm call): both pass over a NaN coordinate, since m starts at 0.
  double m = 0;
  for (int i = 0; i < D; ++i) m = std::max(m, std::abs(a[i]));
  return m;
}

template <int D>
bool is_finite(const Vec<D>& a) {
  for (int i = 0; i < D; ++i)
    if (!std::isfinite(a[i])) return false;
  return true;
}

/// The z component of the 3D cross product: the signed area term of planar curves.
constexpr double cross(const Vec<2>& a, const Vec<2>& b) { return a[0] * b[1] - a[1] * b[0]; }

constexpr Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

/// |a x b| in any dimension, the numerator of curvature.
inline double cross_norm(const Vec<2>& a, const Vec<2>& b) { return std::fabs(cross(a, b)); }
inline double cross_norm(const Vec<3>& a, const Vec<3>& b) { return norm(cross(a, b)); }

/// Linear interpolation (1 - t) a + t b, the step of de Casteljau's algorithm.
template <int D>
constexpr Vec<D> lerp(const Vec<D>& a, const Vec<D>& b, double t) {
  const double s = 1.0 - t;
  Vec<D> r;
  for (int i = 0; i < D; ++i) r[i] = s * a[i] + t * b[i];
  return r;
}

/// The distance from p to the segment [a, b] (to a when the segment is a point): how far a
/// curve point is from a chord, the chord and not its line.
template <int D>
double distance_to_segment(const Vec<D>& p, const Vec<D>& a, const Vec<D>& b) {
  const Vec<D> v = b - a;
  const double vv = dot(v, v);
  const double s = vv > 0 ? std::clamp(dot(p - a, v) / vv, 0.0, 1.0) : 0.0;
  return distance(p, a + s * v);
}

}  // namespace castel
