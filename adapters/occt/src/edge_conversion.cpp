#include "castel/occt/edge_conversion.hpp"

#include <BRep_Tool.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <Precision.hxx>

#include <cmath>

#include "castel/bspline_reparametrization.hpp"
#include "castel/bspline_split_join.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "occt_guard.hpp"

namespace castel::occt {

namespace {

bool same_parameter(double a, double b) { return std::abs(a - b) <= Precision::PConfusion(); }

// The located curve over [first, last] of its parameter.
CurveConversion trimmed(const Handle(Geom_Curve)& located, double first, double last, double tolerance) {
  Handle(Geom_Curve) basis = located;
  while (const auto t = Handle(Geom_TrimmedCurve)::DownCast(basis)) basis = t->BasisCurve();
  const std::string type = basis->DynamicType()->Name();
  if (!basis->IsPeriodic()) {  // a range a few ulps outside the curve's (rounded in the file) is the curve's
    if (first < basis->FirstParameter() && same_parameter(first, basis->FirstParameter())) first = basis->FirstParameter();
    if (last > basis->LastParameter() && same_parameter(last, basis->LastParameter())) last = basis->LastParameter();
  }
  const bool whole = same_parameter(first, basis->FirstParameter()) && same_parameter(last, basis->LastParameter());
  Handle(Geom_BSplineCurve) bspline = Handle(Geom_BSplineCurve)::DownCast(basis);
  if (const auto bezier = Handle(Geom_BezierCurve)::DownCast(basis); !bezier.IsNull())
    bspline = GeomConvert::CurveToBSplineCurve(bezier);  // exact: knots 0 and 1 of multiplicity p + 1
  if (!bspline.IsNull() && (whole || !bspline->IsPeriodic())) {
    BSpline<3> curve = from_occt(bspline);
    if (!whole) curve = segment(curve, first, last);  // exact knot insertion, A5.1
    return {std::move(curve), true, 0.0, type};
  }
  if (whole) return from_occt_curve(basis, tolerance);
  CurveConversion c = from_occt_curve(new Geom_TrimmedCurve(basis, first, last), tolerance);
  c.source = type;
  return c;
}

}  // namespace

CurveConversion from_occt_edge(const TopoDS_Edge& edge, double tolerance) {
  if (edge.IsNull()) throw Error("edge: the TopoDS_Edge is null");
  return detail::guarded("edge", [&] {
    if (BRep_Tool::Degenerated(edge))
      throw Error("edge: degenerated (it has no 3D curve: a pole or a collapsed side of its face)");
    Standard_Real first = 0, last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, first, last);  // located copy
    if (curve.IsNull()) throw Error("edge: it has no 3D curve, only curves on its faces' surfaces");
    if (!(first < last))
      throw Error("edge: its parameter range [" + fmt_number(first) + ", " + fmt_number(last) + "] is empty");
    CurveConversion c = trimmed(curve, first, last, tolerance);
    if (edge.Orientation() == TopAbs_REVERSED) c.curve = reverse(c.curve);
    return c;
  });
}

}  // namespace castel::occt
