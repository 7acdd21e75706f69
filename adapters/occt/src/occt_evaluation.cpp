#include "castel/occt/occt_evaluation.hpp"

#include <Geom2d_BSplineCurve.hxx>
#include <Geom2d_BezierCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>
#include <gp_Vec2d.hxx>

#include <string>
#include <type_traits>

#include "castel/error.hpp"
#include "castel/occt/bezier_conversion.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "occt_guard.hpp"

namespace castel::occt {

namespace {

template <int D>
using BSplineHandle = std::conditional_t<D == 3, Handle(Geom_BSplineCurve), Handle(Geom2d_BSplineCurve)>;
template <int D>
using BezierHandle = std::conditional_t<D == 3, Handle(Geom_BezierCurve), Handle(Geom2d_BezierCurve)>;

template <int D, class P, class V>
std::vector<Vec<D>> castel_values(const P& p, const V& v1, const V& v2, const V& v3, int k) {
  std::vector<Vec<D>> d;
  const auto add = [&](const auto& x) {
    Vec<D> out;
    for (int j = 0; j < D; ++j) out[j] = x.Coord(j + 1);
    d.push_back(out);
  };
  add(p);
  if (k >= 1) add(v1);
  if (k >= 2) add(v2);
  if (k >= 3) add(v3);
  return d;
}

}  // namespace

template <int D>
struct OcctEvaluator<D>::Impl {
  BSplineHandle<D> bspline;
  BezierHandle<D> bezier;
};

template <int D>
OcctEvaluator<D>::OcctEvaluator(const BSpline<D>& curve) : impl_(std::make_unique<Impl>()) {
  impl_->bspline = to_occt(curve);
}

template <int D>
OcctEvaluator<D>::OcctEvaluator(const Bezier<D>& curve) : impl_(std::make_unique<Impl>()) {
  impl_->bezier = to_occt(curve);
}

template <int D>
OcctEvaluator<D>::~OcctEvaluator() = default;
template <int D>
OcctEvaluator<D>::OcctEvaluator(OcctEvaluator&&) noexcept = default;
template <int D>
OcctEvaluator<D>& OcctEvaluator<D>::operator=(OcctEvaluator&&) noexcept = default;

template <int D>
std::vector<Vec<D>> OcctEvaluator<D>::derivatives(double t, int k, Side side) const {
  if (k < 0 || k > 3) throw Error("OCCT's evaluation: derivative order k = " + std::to_string(k) + " must be 0 to 3");
  return detail::guarded("OCCT's evaluation", [&] {
    std::conditional_t<D == 3, gp_Pnt, gp_Pnt2d> p;
    std::conditional_t<D == 3, gp_Vec, gp_Vec2d> v1, v2, v3;
    if (!impl_->bezier.IsNull()) {
      impl_->bezier->D3(t, p, v1, v2, v3);
      return castel_values<D>(p, v1, v2, v3, k);
    }
    const auto& g = impl_->bspline;
    Standard_Integer i1 = 0, i2 = 0;
    g->LocateU(t, 0.0, i1, i2);
    // Between knots i1 and i2; at a knot (i1 == i2) the span on `side`, within the domain.
    Standard_Integer from = i1;
    if (i1 == i2 && side == Side::left) from = i1 - 1;
    if (from < g->FirstUKnotIndex()) from = g->FirstUKnotIndex();
    if (from > g->LastUKnotIndex() - 1) from = g->LastUKnotIndex() - 1;
    g->LocalD3(t, from, from + 1, p, v1, v2, v3);
    return castel_values<D>(p, v1, v2, v3, k);
  });
}

template class OcctEvaluator<2>;
template class OcctEvaluator<3>;

}  // namespace castel::occt
