// The one translation unit of castel::cgal that sees CGAL (and GMP/MPFR through it).
#include "castel/cgal/exact_bezier.hpp"

#include <CGAL/Arr_Bezier_curve_traits_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>
#include <CGAL/Exact_rational.h>
#include <gmpxx.h>
#include <mpfr.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "castel/error.hpp"

namespace castel::cgal {
namespace {

using Q = CGAL::Exact_rational;
static_assert(std::is_same_v<Q, mpq_class>,
              "castel::cgal expects CGAL built with GMPXX (Exact_rational = mpq_class)");

template <int M>
using QVec = std::array<Q, M>;

/// The double nearest to q, ties to even: MPFR rounds the exact rational to 53 bits once.
/// (mpq_get_d truncates, so it is not used.) Subnormal results are not a concern at CAD
/// magnitudes; MPFR's wide exponent range would round those twice.
double nearest(mpq_srcptr q) {
  mpfr_t x;
  mpfr_init2(x, 53);
  mpfr_set_q(x, q, MPFR_RNDN);
  const double d = mpfr_get_d(x, MPFR_RNDN);
  mpfr_clear(x);
  return d;
}

double nearest(const Q& q) { return nearest(q.get_mpq_t()); }

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

Q checked_parameter(double t) {
  if (!(t >= 0.0 && t <= 1.0))
    throw Error("t = " + fmt(t) + " must be in [0, 1] for the exact reference");
  return Q(t);  // exact: every double is a rational
}

Q checked_parameter(long num, long den) {
  if (den <= 0 || num < 0 || num > den)
    throw Error("t = " + std::to_string(num) + "/" + std::to_string(den) +
                " must be a fraction in [0, 1] with a positive denominator");
  Q t{mpz_class(num), mpz_class(den)};
  t.canonicalize();
  return t;
}

void check_order(int k) {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
}

/// Derivatives 0..k at t of the polynomial Bézier curve with poles q (any dimension M):
/// d^j/dt^j = n (n-1) ... (n-j+1) sum_i (Delta^j q)_i B_{i,n-j}(t), each sum by exact de
/// Casteljau. Orders above the degree are zero.
template <int M>
std::vector<QVec<M>> polynomial_derivatives(std::vector<QVec<M>> q, int k, const Q& t) {
  const int n = static_cast<int>(q.size()) - 1;
  const Q s = Q(1) - t;
  std::vector<QVec<M>> d(static_cast<std::size_t>(k) + 1);  // Q() is 0
  Q falling = 1;
  for (int j = 0; j <= k && j <= n; ++j) {
    std::vector<QVec<M>> r(q.begin(), q.begin() + (n - j + 1));
    for (int level = 1; level <= n - j; ++level)
      for (int i = 0; i + level <= n - j; ++i)
        for (int c = 0; c < M; ++c) r[i][c] = s * r[i][c] + t * r[i + 1][c];
    for (int c = 0; c < M; ++c) d[j][c] = falling * r[0][c];
    falling *= n - j;
    for (int i = 0; i < n - j; ++i)
      for (int c = 0; c < M; ++c) q[i][c] = q[i + 1][c] - q[i][c];
  }
  return d;
}

template <int D>
std::vector<Vec<D>> round_all(const std::vector<QVec<D>>& e) {
  std::vector<Vec<D>> out(e.size());
  for (std::size_t j = 0; j < e.size(); ++j)
    for (int c = 0; c < D; ++c) out[j][c] = nearest(e[j][c]);
  return out;
}

template <int D>
std::vector<QVec<D>> exact_derivatives_q(const Bezier<D>& curve, const Q& t, int k) {
  check_order(k);
  const auto& poles = curve.poles();
  if (!curve.is_rational()) {
    std::vector<QVec<D>> q(poles.size());
    for (std::size_t i = 0; i < poles.size(); ++i)
      for (int c = 0; c < D; ++c) q[i][c] = Q(poles[i][c]);
    return polynomial_derivatives<D>(std::move(q), k, t);
  }
  // Homogeneous (w P, w), exact products of the doubles.
  std::vector<QVec<D + 1>> h(poles.size());
  for (std::size_t i = 0; i < poles.size(); ++i) {
    const Q w(curve.weights()[i]);
    for (int c = 0; c < D; ++c) h[i][c] = Q(poles[i][c]) * w;
    h[i][D] = w;
  }
  const std::vector<QVec<D + 1>> a = polynomial_derivatives<D + 1>(std::move(h), k, t);
  // C^(j) = (A^(j) - sum_{i=1..j} C(j,i) w^(i) C^(j-i)) / w.
  std::vector<QVec<D>> d(static_cast<std::size_t>(k) + 1);
  const Q& w0 = a[0][D];
  for (int j = 0; j <= k; ++j) {
    QVec<D> v;
    for (int c = 0; c < D; ++c) v[c] = a[j][c];
    Q binom = 1;  // C(j, i)
    for (int i = 1; i <= j; ++i) {
      binom = binom * (j - i + 1) / i;
      const Q f = binom * a[i][D];
      for (int c = 0; c < D; ++c) v[c] -= f * d[j - i][c];
    }
    for (int c = 0; c < D; ++c) d[j][c] = v[c] / w0;
  }
  return d;
}

// CGAL's arrangement traits on CORE rationals, as in the notes (§2.2).
using Nt_traits = CGAL::CORE_algebraic_number_traits;
using Rational = Nt_traits::Rational;  // CORE::BigRat
using Algebraic = Nt_traits::Algebraic;
using Rat_kernel = CGAL::Cartesian<Rational>;
using Alg_kernel = CGAL::Cartesian<Algebraic>;
using Traits_2 = CGAL::Arr_Bezier_curve_traits_2<Rat_kernel, Alg_kernel, Nt_traits>;
using Bezier_curve_2 = Traits_2::Curve_2;

Vec<2> arrangement_point(const Bezier<2>& curve, const Q& t) {
  if (curve.is_rational())
    throw Error("cgal_arrangement_point: CGAL::Arr_Bezier_curve_traits_2 takes polynomial "
                "curves only; this curve has weights");
  std::vector<Rat_kernel::Point_2> cp;
  cp.reserve(curve.poles().size());
  for (const auto& p : curve.poles())
    cp.emplace_back(Rational(p[0]), Rational(p[1]));  // BigRat(double) is exact
  const Bezier_curve_2 b(cp.begin(), cp.end());
  const Rat_kernel::Point_2 r = b(Rational(t.get_mpq_t()));
  return {{nearest(r.x().get_mp()), nearest(r.y().get_mp())}};
}

}  // namespace

template <int D>
std::vector<Vec<D>> exact_derivatives(const Bezier<D>& curve, double t, int k) {
  return round_all<D>(exact_derivatives_q<D>(curve, checked_parameter(t), k));
}

template <int D>
std::vector<Vec<D>> exact_derivatives(const Bezier<D>& curve, long num, long den, int k) {
  return round_all<D>(exact_derivatives_q<D>(curve, checked_parameter(num, den), k));
}

template <int D>
Vec<D> exact_point(const Bezier<D>& curve, double t) {
  return exact_derivatives<D>(curve, t, 0)[0];
}

template <int D>
Vec<D> exact_point(const Bezier<D>& curve, long num, long den) {
  return exact_derivatives<D>(curve, num, den, 0)[0];
}

Vec<2> cgal_arrangement_point(const Bezier<2>& polynomial_curve, double t) {
  return arrangement_point(polynomial_curve, checked_parameter(t));
}

Vec<2> cgal_arrangement_point(const Bezier<2>& polynomial_curve, long num, long den) {
  return arrangement_point(polynomial_curve, checked_parameter(num, den));
}

template std::vector<Vec<2>> exact_derivatives<2>(const Bezier<2>&, double, int);
template std::vector<Vec<3>> exact_derivatives<3>(const Bezier<3>&, double, int);
template std::vector<Vec<2>> exact_derivatives<2>(const Bezier<2>&, long, long, int);
template std::vector<Vec<3>> exact_derivatives<3>(const Bezier<3>&, long, long, int);
template Vec<2> exact_point<2>(const Bezier<2>&, double);
template Vec<3> exact_point<3>(const Bezier<3>&, double);
template Vec<2> exact_point<2>(const Bezier<2>&, long, long);
template Vec<3> exact_point<3>(const Bezier<3>&, long, long);

}  // namespace castel::cgal
