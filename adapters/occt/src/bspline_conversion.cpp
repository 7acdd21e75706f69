#include "castel/occt/bspline_conversion.hpp"

#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>

#include <string>
#include <type_traits>
#include <vector>

#include "castel/error.hpp"
#include "castel/limits.hpp"
#include "castel/format.hpp"
#include "occt_guard.hpp"

namespace castel::occt {
namespace {

using detail::castel_weights;
using detail::guarded;

// OCCT's knots: the distinct values of the flat vector with their multiplicities, over
// the whole vector (non-periodic) or over one period [u_p, u_n] (periodic).
struct DistinctKnots {
  std::vector<double> values;
  std::vector<int> multiplicities;
};

template <int D>
DistinctKnots distinct_knots(const BSpline<D>& c) {
  const auto& u = c.knots();
  const int p = c.degree();
  const std::size_t first = c.is_periodic() ? static_cast<std::size_t>(p) : 0;
  const std::size_t last = c.is_periodic() ? static_cast<std::size_t>(c.pole_count()) : u.size() - 1;
  DistinctKnots k;
  for (std::size_t i = first; i <= last; ++i) {
    if (!k.values.empty() && u[i] == k.values.back()) {
      ++k.multiplicities.back();
      continue;
    }
    k.values.push_back(u[i]);
    k.multiplicities.push_back(1);
  }
  if (c.is_periodic()) {
    // The period's ends count their copies on both sides of u_p (and of u_n): equal by
    // periodicity, and OCCT requires them equal.
    int before = 0;
    for (std::size_t i = first; i-- > 0 && u[i] == u[first];) ++before;
    k.multiplicities.front() += before;
    k.multiplicities.back() = k.multiplicities.front();
  }
  for (std::size_t j = 1; j + 1 < k.values.size(); ++j)
    if (k.multiplicities[j] > p)
      throw Error("curve: knot " + fmt_number(k.values[j]) + " has multiplicity " +
                  std::to_string(k.multiplicities[j]) + " = degree + 1 (a break), which one OCCT "
                  "B-spline cannot hold; split the curve there first");
  return k;
}

// Every castel B-spline fits in OCCT's (limits.hpp): nothing to check at run time.
static_assert(max_degree <= max_bspline_degree);

// The poles OCCT keeps: all, or the distinct ones of a periodic curve.
template <int D>
std::size_t occt_pole_count(const BSpline<D>& c) {
  return static_cast<std::size_t>(c.pole_count() - (c.is_periodic() ? c.degree() : 0));
}

template <int D>
void fill_knots(const BSpline<D>& c, TColStd_Array1OfReal& knots, TColStd_Array1OfInteger& mults,
                TColStd_Array1OfReal& weights) {
  const DistinctKnots k = distinct_knots(c);
  knots.Resize(1, static_cast<Standard_Integer>(k.values.size()), false);
  mults.Resize(1, static_cast<Standard_Integer>(k.values.size()), false);
  for (std::size_t j = 0; j < k.values.size(); ++j) {
    knots(static_cast<Standard_Integer>(j) + 1) = k.values[j];
    mults(static_cast<Standard_Integer>(j) + 1) = k.multiplicities[j];
  }
  const std::size_t n = occt_pole_count(c);
  weights.Resize(1, static_cast<Standard_Integer>(n), false);
  for (std::size_t i = 0; i < n; ++i) weights(static_cast<Standard_Integer>(i) + 1) = c.weight(static_cast<int>(i));
}

// castel's flat knots of a periodic OCCT curve (distinct knots k_1 .. k_K, multiplicities
// m_1 .. m_K, m distinct poles): the period's sequence F = k_1 x m_1, ..., k_K-1 x m_K-1
// continued by the period T = k_K - k_1, placed so that u_p = k_1 is the last copy of k_1:
// u_j = F[(j - s) mod m] + T floor((j - s) / m) with s = p - m_1 + 1, j = 0 .. m + 2p.
std::vector<double> periodic_knots(int degree, const TColStd_Array1OfReal& k,
                                   const TColStd_Array1OfInteger& mults) {
  std::vector<double> period;
  for (Standard_Integer i = k.Lower(); i < k.Upper(); ++i)
    period.insert(period.end(), static_cast<std::size_t>(mults(i)), k(i));
  const double T = k(k.Upper()) - k(k.Lower());
  const long m = static_cast<long>(period.size());
  const long s = degree - mults(mults.Lower()) + 1;
  std::vector<double> u;
  for (long j = 0; j <= m + 2 * degree; ++j) {
    const long r = j - s;
    const long q = r >= 0 ? r / m : -((-r + m - 1) / m);  // floor(r / m)
    u.push_back(period[static_cast<std::size_t>(r - q * m)] + T * static_cast<double>(q));
  }
  return u;
}

// castel's curve from OCCT's arrays, poles unwrapped when periodic.
template <int D, class Curve>
BSpline<D> from_arrays(const Curve& c) {
  std::vector<Vec<D>> poles = detail::castel_poles<D>(c->Poles());
  std::vector<double> weights = castel_weights(c->Weights());
  const int degree = c->Degree();
  const bool periodic = c->IsPeriodic();
  std::vector<double> knots;
  if (periodic) {
    for (int i = 0; i < degree; ++i) {
      poles.push_back(poles[static_cast<std::size_t>(i)]);
      if (!weights.empty()) weights.push_back(weights[static_cast<std::size_t>(i)]);
    }
    knots = periodic_knots(degree, c->Knots(), c->Multiplicities());
  } else {
    const auto& flat = c->KnotSequence();
    for (Standard_Integer i = flat.Lower(); i <= flat.Upper(); ++i) knots.push_back(flat(i));
  }
  return BSpline<D>(degree, std::move(knots), std::move(poles), std::move(weights), periodic);
}

// Geom_BSplineCurve for D = 3, Geom2d_BSplineCurve for D = 2.
template <int D>
auto occt_curve(const BSpline<D>& c) {
  using Curve = std::conditional_t<D == 3, Geom_BSplineCurve, Geom2d_BSplineCurve>;
  return guarded(D == 3 ? "to_occt(BSpline<3>)" : "to_occt(BSpline<2>)", [&]() -> Handle(Curve) {
    TColStd_Array1OfReal knots(1, 1), weights(1, 1);
    TColStd_Array1OfInteger mults(1, 1);
    fill_knots(c, knots, mults, weights);
    const auto poles = detail::occt_poles(c.poles(), occt_pole_count(c));
    if (!c.is_rational()) return new Curve(poles, knots, mults, c.degree(), c.is_periodic());
    if constexpr (D == 3)  // CheckRational off: equal weights stay (Geom2d has no such switch)
      return new Curve(poles, weights, knots, mults, c.degree(), c.is_periodic(), false);
    else
      return new Curve(poles, weights, knots, mults, c.degree(), c.is_periodic());
  });
}

}  // namespace

Handle(Geom_BSplineCurve) to_occt(const BSpline<3>& c) { return occt_curve(c); }

Handle(Geom2d_BSplineCurve) to_occt(const BSpline<2>& c) { return occt_curve(c); }

BSpline<3> from_occt(const Handle(Geom_BSplineCurve)& curve) {
  if (curve.IsNull()) throw Error("from_occt: the Geom_BSplineCurve handle is null");
  return guarded("from_occt(Geom_BSplineCurve)", [&] {
    return from_arrays<3>(curve);
  });
}

BSpline<2> from_occt(const Handle(Geom2d_BSplineCurve)& curve) {
  if (curve.IsNull()) throw Error("from_occt: the Geom2d_BSplineCurve handle is null");
  return guarded("from_occt(Geom2d_BSplineCurve)", [&] {
    return from_arrays<2>(curve);
  });
}

}  // namespace castel::occt
