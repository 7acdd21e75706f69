// Private to castel::cgal: the exact rationals, their one rounding to double, and the exact
// quotient rule that the Bézier and B-spline references share. Includes CGAL, so only the
// adapter's sources may include it.
#pragma once

#include <CGAL/Exact_rational.h>
#include <gmpxx.h>
#include <mpfr.h>

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

#include "castel/error.hpp"
#include "castel/vec.hpp"

namespace castel::cgal::detail {

using Q = CGAL::Exact_rational;
static_assert(std::is_same_v<Q, mpq_class>,
              "castel::cgal expects CGAL built with GMPXX (Exact_rational = mpq_class)");

template <int M>
using QVec = std::array<Q, M>;

/// The double nearest to q, ties to even: MPFR rounds the exact rational to 53 bits once.
/// (mpq_get_d truncates, so it is not used.) Subnormal results are not a concern at CAD
/// magnitudes; MPFR's wide exponent range would round those twice.
inline double nearest(mpq_srcptr q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q, MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

inline double nearest(const Q& q) { return nearest(q.get_mpq_t()); }

inline void check_order(int k) {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
}

/// Each coordinate of each exact vector rounded once to the nearest double.
template <int D>
std::vector<Vec<D>> round_all(const std::vector<QVec<D>>& e) {
  std::vector<Vec<D>> out(e.size());
  for (std::size_t j = 0; j < e.size(); ++j)
    for (int c = 0; c < D; ++c) out[j][c] = nearest(e[j][c]);
  return out;
}

/// Cartesian derivatives from the derivatives a[0..k] of the homogeneous curve (w C, w), in
/// exact arithmetic (The NURBS Book eq. 4.8):
/// C^(j) = (A^(j) - sum_{i=1..j} C(j,i) w^(i) C^(j-i)) / w.
template <int D>
std::vector<QVec<D>> quotient_rule(const std::vector<QVec<D + 1>>& a) {
  std::vector<QVec<D>> d(a.size());
  const Q& w0 = a[0][D];
  for (std::size_t j = 0; j < a.size(); ++j) {
    QVec<D> v;
    for (int c = 0; c < D; ++c) v[c] = a[j][c];
    Q binom = 1;  // C(j, i)
    for (std::size_t i = 1; i <= j; ++i) {
      binom = binom * static_cast<long>(j - i + 1) / static_cast<long>(i);
      const Q f = binom * a[i][D];
      for (int c = 0; c < D; ++c) v[c] -= f * d[j - i][c];
    }
    for (int c = 0; c < D; ++c) d[j][c] = v[c] / w0;
  }
  return d;
}

}  // namespace castel::cgal::detail
