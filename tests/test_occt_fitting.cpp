#include <boost/test/unit_test.hpp>

#include <GeomAPI_PointsToBSpline.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Pnt.hxx>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "castel/function_approximation.hpp"
#include "castel/vec.hpp"

using castel::Vec3;

namespace {

// The lecture's helix, r = 10, b = 2, t in [0, 4 pi] (lecture 14; see test_fitting.cpp).
Vec3 helix(double t) { return {{10 * std::cos(t), 10 * std::sin(t), 2 * t}}; }

// The lecture's tennis-ball seam with + b sin 3s in y, a = 1, b = 1/3, c = 2/sqrt(3), d = 0:
// on the ball of radius 4/3 (mathcurve.com, "Seam line of a tennis ball"; test_fitting.cpp
// says why the printed sign is changed).
Vec3 tennis_seam(double t) {
  const double a = 1, b = 1.0 / 3, c = 2 / std::sqrt(3.0);
  const double s = t + std::numbers::pi / 4;
  return {{a * std::cos(s) - b * std::cos(3 * s), a * std::sin(s) + b * std::sin(3 * s), c * std::sin(2 * t)}};
}

Vec3 vec(const gp_Pnt& p) { return {{p.X(), p.Y(), p.Z()}}; }

struct Row {
  std::string curve;
  double tol;
  int castel_poles;
  double castel_dense;
  int occt_poles = 0, occt_degree = 0;
  double occt_samples = NAN, occt_dense = NAN;
  std::string occt_note;
};

// OCCT's fit of the same samples with the same parameters and Tol3D = tol; its error
// measured by us, at the samples and at 20000 random parameters (IsDone() is always true).
void occt_fit(const std::function<Vec3(double)>& f, double first, double last, std::size_t samples,
              int deg_max, Row& row) {
  const std::size_t intervals = samples - 1;
  const double h = (last - first) / static_cast<double>(intervals);
  TColgp_Array1OfPnt pts(1, static_cast<int>(samples));
  TColStd_Array1OfReal par(1, static_cast<int>(samples));
  std::vector<double> t(samples);
  for (std::size_t k = 0; k < samples; ++k) {
    t[k] = k == intervals ? last : first + static_cast<double>(k) * h;  // castel's samples
    const Vec3 q = f(t[k]);
    pts.SetValue(static_cast<int>(k) + 1, gp_Pnt(q[0], q[1], q[2]));
    par.SetValue(static_cast<int>(k) + 1, t[k]);
  }
  try {
    GeomAPI_PointsToBSpline fit(pts, par, 3, deg_max, GeomAbs_C2, row.tol);
    const Handle(Geom_BSplineCurve)& c = fit.Curve();
    row.occt_poles = c->NbPoles();
    row.occt_degree = c->Degree();
    BOOST_TEST(c->FirstParameter() == first, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(c->LastParameter() == last, boost::test_tools::tolerance(1e-12));
    row.occt_samples = 0;
    for (std::size_t k = 0; k < samples; ++k)
      row.occt_samples = std::max(row.occt_samples, castel::distance(vec(c->Value(t[k])), f(t[k])));
    std::mt19937 rng(2718);
    std::uniform_real_distribution<double> where(first, last);
    row.occt_dense = row.occt_samples;
    for (int k = 0; k < 20000; ++k) {
      const double s = where(rng);
      row.occt_dense = std::max(row.occt_dense, castel::distance(vec(c->Value(s)), f(s)));
    }
  } catch (const Standard_Failure& e) {
    row.occt_note = std::string("Standard_Failure: ") + e.GetMessageString();
  }
}

std::vector<Row> measure(const char* name, const std::function<Vec3(double)>& f, double first,
                         double last, int deg_max) {
  std::vector<Row> rows;
  for (double tol : {1e-2, 1e-3, 1e-4}) {
    const auto fit = castel::approximate_function<3>(f, first, last, tol);
    std::mt19937 rng(2718);
    std::uniform_real_distribution<double> where(first, last);
    double dense = 0;
    for (int k = 0; k < 20000; ++k) {
      const double s = where(rng);
      dense = std::max(dense, castel::distance(fit.curve.evaluate(s), f(s)));
    }
    Row row{name, tol, fit.curve.pole_count(), dense, 0, 0, NAN, NAN, {}};
    occt_fit(f, first, last, fit.fit_samples, deg_max, row);
    rows.push_back(row);
  }
  return rows;
}

void log_table(const std::vector<Row>& rows, int deg_max) {
  std::ostringstream s;
  s << "GeomAPI_PointsToBSpline(DegMin 3, DegMax " << deg_max << ", C2) vs castel (degree 3)\n"
    << "| curve | tol | castel poles | castel max err | OCCT poles (degree) | OCCT err at samples | OCCT max err |\n";
  for (const auto& r : rows)
    s << "| " << r.curve << " | " << r.tol << " | " << r.castel_poles << " | " << std::setprecision(3)
      << r.castel_dense << " | " << r.occt_poles << " (" << r.occt_degree << ") | " << r.occt_samples
      << " | " << r.occt_dense << " |" << (r.occt_note.empty() ? "" : " " + r.occt_note) << "\n";
  BOOST_TEST_MESSAGE(s.str());
}

}  // namespace

// Measured on this machine (OCCT 7.6.3): with DegMax 3 OCCT's cubic has 1 to 3 poles fewer
// than castel's (ratio <= 1.1) but exceeds Tol3D on the dense check in some cases (helix at
// 1e-4: 1.02e-4, seam at 1e-3: 1.07e-3); with DegMax 8 it raises the degree to 7-8 and
// uses up to 1.85 times fewer poles. The factors asserted leave room for rounding only.
BOOST_AUTO_TEST_CASE(castel_against_geomapi_points_to_bspline) {
  for (int deg_max : {3, 8}) {
    const double factor = deg_max == 3 ? 1.2 : 2.0;  // castel poles <= factor * OCCT poles
    std::vector<Row> rows = measure("helix", helix, 0.0, 4 * std::numbers::pi, deg_max);
    const auto seam = measure("seam", tennis_seam, 0.0, 2 * std::numbers::pi, deg_max);
    rows.insert(rows.end(), seam.begin(), seam.end());
    log_table(rows, deg_max);
    for (const auto& r : rows) {
      BOOST_TEST(r.castel_dense <= r.tol);
      BOOST_TEST(r.occt_note.empty());
      BOOST_TEST(r.occt_poles > 0);
      BOOST_TEST(r.castel_poles <= factor * r.occt_poles);
    }
  }
}
