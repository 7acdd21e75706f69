#include <boost/test/unit_test.hpp>

#include <GC_MakeArcOfCircle.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Ellipse.hxx>
#include <Geom_Hyperbola.hxx>
#include <Geom_Line.hxx>
#include <Geom_OffsetCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Hypr.hxx>
#include <gp_Lin.hxx>

#include <cmath>
#include <numbers>

#include "castel/differential_geometry.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/curve_conversion.hpp"
#include "support.hpp"

// Any Geom_Curve as a castel B-spline: conics and lines exactly, the rest approximated with
// a measured error.

using namespace castel;
using castel::test::error_message;

namespace {

const gp_Ax2 frame(gp_Pnt(1, 2, 3), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0));

// Largest |C(t)| - r over the B-spline's domain, both sides of every knot included.
double off_circle(const BSpline<3>& c, double r) {
  double worst = 0;
  for (int k = 0; k <= 400; ++k) {
    const double t = k == 400 ? c.domain().last : c.domain().first + c.domain().length() * k / 400.0;
    const Vec3 p = c.evaluate(t);
    worst = std::max(worst, std::fabs(std::hypot(p[0] - 1, p[1] - 2, p[2] - 3) - r));
  }
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(circles_and_arcs_are_exact) {
  const auto full = occt::from_occt_curve(new Geom_Circle(gp_Circ(frame, 3.0)));
  BOOST_TEST(full.exact);
  BOOST_TEST(full.source == "Geom_Circle");
  BOOST_TEST(full.curve.is_rational());
  BOOST_TEST(off_circle(full.curve, 3.0) <= 1e-14 * 3);
  for (int k = 0; k <= 200; ++k) {
    const double t = full.curve.domain().first + full.curve.domain().length() * k / 200.0;
    BOOST_TEST(std::fabs(curvature(full.curve, t) - 1.0 / 3) <= 1e-12 / 3);
  }
  // A trimmed arc: its ends are OCCT's, exactly as far as rounding goes.
  const Handle(Geom_TrimmedCurve) arc = new Geom_TrimmedCurve(new Geom_Circle(gp_Circ(frame, 2.0)), 0.3, 2.5);
  const auto a = occt::from_occt_curve(arc);
  BOOST_TEST(a.exact);
  BOOST_TEST(off_circle(a.curve, 2.0) <= 1e-14 * 2);
  for (const auto& [t, end] : {std::pair{a.curve.domain().first, arc->Value(0.3)}, std::pair{a.curve.domain().last, arc->Value(2.5)}}) {
    const Vec3 p = a.curve.evaluate(t);
    BOOST_TEST(std::hypot(p[0] - end.X(), p[1] - end.Y(), p[2] - end.Z()) <= 1e-14 * 4);
  }
}

BOOST_AUTO_TEST_CASE(lines_ellipses_hyperbolas) {
  const Handle(Geom_TrimmedCurve) segment = new Geom_TrimmedCurve(new Geom_Line(gp_Lin(gp_Pnt(0, 0, 0), gp_Dir(1, 1, 0))), -1.0, 4.0);
  const auto s = occt::from_occt_curve(segment);
  BOOST_TEST(s.curve.degree() == 1);
  for (double t : {-1.0, 0.5, 4.0}) {
    const gp_Pnt p = segment->Value(t);
    const Vec3 q = s.curve.evaluate(t);  // a line keeps its parameter
    BOOST_TEST(std::hypot(p.X() - q[0], p.Y() - q[1], p.Z() - q[2]) <= 1e-14 * 4);
  }
  const auto e = occt::from_occt_curve(new Geom_Ellipse(gp_Elips(frame, 5.0, 2.0)));
  const auto h = occt::from_occt_curve(new Geom_TrimmedCurve(new Geom_Hyperbola(gp_Hypr(frame, 3.0, 1.5)), -1.2, 0.8));
  for (int k = 0; k <= 100; ++k) {
    const double te = e.curve.domain().first + e.curve.domain().length() * k / 100.0;
    const Vec3 p = e.curve.evaluate(te);
    BOOST_TEST(std::fabs((p[0] - 1) * (p[0] - 1) / 25 + (p[1] - 2) * (p[1] - 2) / 4 - 1) <= 1e-14);
    const double th = h.curve.domain().first + h.curve.domain().length() * k / 100.0;
    const Vec3 q = h.curve.evaluate(th);
    BOOST_TEST(std::fabs((q[0] - 1) * (q[0] - 1) / 9 - (q[1] - 2) * (q[1] - 2) / 2.25 - 1) <= 1e-13);
  }
  BOOST_TEST(error_message([] { occt::from_occt_curve(new Geom_Line(gp_Lin(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)))); }) ==
             "curve: the Geom_Line is unbounded; trim it (Geom_TrimmedCurve) first");
  BOOST_TEST(error_message([] { occt::from_occt_curve(Handle(Geom_Curve)()); }) ==
             "from_occt_curve: the Geom_Curve handle is null");
}

// An offset of a B-spline is not a B-spline: approximated, its error measured here again.
BOOST_AUTO_TEST_CASE(offset_curves_are_approximated_with_their_error) {
  const BSpline<3> base(3, {0, 0, 0, 0, 1, 2, 2, 2, 2}, {{{0, 0, 0}}, {{1, 2, 0}}, {{3, 2, 0}}, {{4, 0, 0}}, {{6, 1, 0}}});
  const Handle(Geom_OffsetCurve) offset = new Geom_OffsetCurve(occt::to_occt(base), 0.5, gp_Dir(0, 0, 1));
  for (double tol : {1e-4, 1e-7}) {
    const auto o = occt::from_occt_curve(offset, tol);
    BOOST_TEST(!o.exact);
    BOOST_TEST(o.source == "Geom_OffsetCurve");
    BOOST_TEST(o.error <= tol);
    double worst = 0;
    for (int k = 0; k <= 997; ++k) {
      const double t = 2.0 * k / 997.0;
      const gp_Pnt p = offset->Value(t);
      const Vec3 q = o.curve.evaluate(t);
      worst = std::max(worst, std::hypot(p.X() - q[0], p.Y() - q[1], p.Z() - q[2]));
    }
    BOOST_TEST(worst <= tol);
    BOOST_TEST_MESSAGE("offset at " << tol << ": " << o.curve.pole_count() << " poles, error " << o.error);
  }
}
