// castel_convert result curve: a DRAW curve through castel's B-spline and back to a new
// Geom_BSplineCurve (bspline_conversion.hpp: exact, bit for bit), with its distance to the
// original measured at 1000 samples.
#include <DrawTrSurf.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_Line.hxx>
#include <Geom_TrimmedCurve.hxx>

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/curve_conversion.hpp"
#include "commands.hpp"
#include "draw_arguments.hpp"

namespace castel::draw {

namespace {

constexpr const char* usage = "castel_convert result curve";
constexpr int samples = 1000;

// B-splines, Béziers and lines keep their parameter through the conversion; conics take
// OCCT's rational one (curve_conversion.hpp), so they are compared at the nearest points.
bool keeps_parameter(Handle(Geom_Curve) curve) {
  while (curve->IsKind(STANDARD_TYPE(Geom_TrimmedCurve))) curve = Handle(Geom_TrimmedCurve)::DownCast(curve)->BasisCurve();
  return curve->IsKind(STANDARD_TYPE(Geom_BSplineCurve)) || curve->IsKind(STANDARD_TYPE(Geom_BezierCurve)) ||
         curve->IsKind(STANDARD_TYPE(Geom_Line));
}

// The largest distance from `result` at `samples` equal parameters to `original`: at the
// same parameters, or to the nearest point of the original over its range.
double max_distance(const Handle(Geom_Curve)& original, const Handle(Geom_BSplineCurve)& result, bool same_parameter) {
  const double a = result->FirstParameter(), b = result->LastParameter();
  const double oa = original->FirstParameter(), ob = original->LastParameter();
  double worst = 0;
  for (int i = 0; i < samples; ++i) {
    const double t = i == samples - 1 ? b : a + (b - a) * i / (samples - 1);
    const gp_Pnt p = result->Value(t);
    double d;
    if (same_parameter) {
      d = p.Distance(original->Value(t));
    } else {
      d = std::min(p.Distance(original->Value(oa)), p.Distance(original->Value(ob)));
      GeomAPI_ProjectPointOnCurve projection(p, original, oa, ob);
      if (projection.NbPoints() > 0) d = std::min(d, projection.LowerDistance());
    }
    worst = std::max(worst, d);
  }
  return worst;
}

// The same poles, weights, knots, multiplicities, degree and periodicity, bit for bit.
bool same_bspline(const Handle(Geom_BSplineCurve)& a, const Handle(Geom_BSplineCurve)& b) {
  if (a->Degree() != b->Degree() || a->IsPeriodic() != b->IsPeriodic() || a->NbPoles() != b->NbPoles() ||
      a->NbKnots() != b->NbKnots() || a->IsRational() != b->IsRational())
    return false;
  for (int i = 1; i <= a->NbPoles(); ++i) {
    const gp_Pnt p = a->Pole(i), q = b->Pole(i);
    if (p.X() != q.X() || p.Y() != q.Y() || p.Z() != q.Z() || a->Weight(i) != b->Weight(i)) return false;
  }
  for (int i = 1; i <= a->NbKnots(); ++i)
    if (a->Knot(i) != b->Knot(i) || a->Multiplicity(i) != b->Multiplicity(i)) return false;
  return true;
}

int convert(Draw_Interpretor& di, Standard_Integer argc, const char** argv) {
  return run_command(di, "castel_convert", usage, [&] {
    if (argc != 3) throw UsageError("give a result name and a curve");
    const Handle(Geom_Curve) original = curve_variable(argv[2]);
    if (original.IsNull()) throw UsageError(std::string("'") + argv[2] + "' is not a 3D curve of DRAW");
    const occt::CurveConversion c = occt::from_occt_curve(original);
    const Handle(Geom_BSplineCurve) result = occt::to_occt(c.curve);
    DrawTrSurf::Set(argv[1], result);
    const bool same_parameter = keeps_parameter(original);
    std::string text = fmt::format("{}: B-spline of degree {}, {} poles, {} knots, {}{}; from {} {}\n", argv[1],
                                   result->Degree(), result->NbPoles(), result->NbKnots(),
                                   result->IsRational() ? "rational" : "polynomial",
                                   result->IsPeriodic() ? ", periodic" : "", c.source,
                                   c.exact ? std::string("exactly") : fmt::format("approximated within {:.3g}", c.error));
    if (const Handle(Geom_BSplineCurve) b = Handle(Geom_BSplineCurve)::DownCast(original); !b.IsNull())
      text += fmt::format("  bit for bit: {}\n", same_bspline(b, result) ? "yes" : "no");
    text += fmt::format("  max distance to {} at {} samples: {:.6g} ({})\n", argv[2], samples,
                        max_distance(original, result, same_parameter),
                        same_parameter ? "same parameters" : "to the nearest point");
    print(di, text);
    return 0;
  });
}

}  // namespace

void add_convert(Draw_Interpretor& di) {
  di.Add("castel_convert",
         "castel_convert result curve\n"
         "\t\tthe curve through castel's B-spline and back to a new Geom_BSplineCurve: B-splines and\n"
         "\t\tBeziers bit for bit, lines and conics exactly (rational), other curves approximated\n"
         "\t\twith the error measured; prints its degree, poles, knots and the largest distance to\n"
         "\t\tthe original at 1000 samples (same parameters, or nearest points for conics).",
         __FILE__, convert, command_group);
}

}  // namespace castel::draw
