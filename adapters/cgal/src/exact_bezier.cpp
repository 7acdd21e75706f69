// The one translation unit of castel::cgal that sees CGAL (and GMP/MPFR through it).
#include "castel/cgal/exact_bezier.hpp"

#include <CGAL/Arr_Bezier_curve_traits_2.h>
#include <CGAL/CORE_algebraic_number_traits.h>
#include <CGAL/Cartesian.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "castel/error.hpp"
#include "exact_arithmetic.hpp"

namespace castel::cgal {
namespace {

using detail::check_order;
using detail::nearest;
using detail::Q;
using detail::QVec;
using detail::quotient_rule;
using detail::round_all;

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
  return quotient_rule<D>(polynomial_derivatives<D + 1>(std::move(h), k, t));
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
