#define BOOST_TEST_MODULE occt_continuity
// GCC 12 at -O2 sees boost::function's buffer in the precondition decorator as uninitialised
// (a false positive in this file's static initialisation only).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/test/unit_test.hpp>

#include <Geom_BSplineCurve.hxx>
#include <LocalAnalysis_CurveContinuity.hxx>
#include <Standard_Failure.hxx>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "castel/curve_continuity.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/model.hpp"
#include "support_files.hpp"

using namespace castel;

namespace {

struct Counts {
  int joints = 0, knots = 0, seams = 0;  // measured
  int g1 = 0, g2 = 0, cusps = 0, gaps = 0;
  int c0_knots = 0, c0_knots_g1 = 0;  // knots whose multiplicity says C0 (m >= p), and of those G1 or better
};

bool finite(const JointContinuity& j) {
  return std::isfinite(j.gap) && std::isfinite(j.angle_deg) && !std::isnan(j.curvature_in) &&
         !std::isnan(j.curvature_out) && std::isfinite(j.curvature_rel) && std::isfinite(j.curvature_vector_rel) &&
         std::isfinite(j.curvature_rate_rel) && j.G >= -1 && j.G <= 3 && j.C >= -1 && j.C <= 3;
}

void count(const JointContinuity& j, Counts& c) {
  BOOST_TEST(finite(j));
  c.g1 += j.G >= 1;
  c.g2 += j.G >= 2;
  c.cusps += j.reason == "cusp: the tangent reverses";
  c.gaps += j.G == -1;
}

Counts analyse(const occt::Model& m) {
  Counts c;
  for (const auto& mc : m.curves) {
    for (const auto& k : knot_continuity(mc.curve)) {
      ++c.knots;
      count(k.joint, c);
      if (k.multiplicity >= mc.curve.degree()) {
        ++c.c0_knots;
        c.c0_knots_g1 += k.joint.G >= 1;
      }
    }
    if (const auto s = seam_continuity(mc.curve)) {
      ++c.seams;
      count(*s, c);
    }
  }
  for (const auto& w : m.wires) {
    std::vector<ChainLink<3>> links;
    for (std::size_t i = 0; i < w.curves.size(); ++i) links.push_back({&m.curves[w.curves[i]].curve, w.reversed[i]});
    for (const auto& j : chain_continuity(links, w.closed)) {
      ++c.joints;
      count(j, c);
    }
  }
  return c;
}

}  // namespace

// Every joint, knot and seam of every real file gets a verdict with finite values, no
// exception. The totals are recorded here; the per-file figures are printed.
BOOST_AUTO_TEST_CASE(every_joint_of_the_real_files, *boost::unit_test::precondition(castel::test::have_real_files())) {
  Counts total;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(castel::test::real_files_dir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".stp" && ext != ".igs") continue;
    ++files;
    const occt::Model m = occt::read_model(entry.path().string());
    const Counts c = analyse(m);
    BOOST_TEST_MESSAGE(entry.path().filename().string()
                       << ": " << c.joints << " joints, " << c.knots << " knots, " << c.seams << " seams; G1 " << c.g1
                       << ", G2 " << c.g2 << ", cusps " << c.cusps << ", gaps " << c.gaps << "; C0 knots "
                       << c.c0_knots << " (" << c.c0_knots_g1 << " G1)");
    total.joints += c.joints, total.knots += c.knots, total.seams += c.seams, total.g1 += c.g1, total.g2 += c.g2;
    total.cusps += c.cusps, total.gaps += c.gaps, total.c0_knots += c.c0_knots, total.c0_knots_g1 += c.c0_knots_g1;
  }
  BOOST_TEST_MESSAGE("total: " << total.joints << " joints, " << total.knots << " knots, " << total.seams
                               << " seams; G1 " << total.g1 << ", G2 " << total.g2 << ", cusps " << total.cusps
                               << ", gaps " << total.gaps << "; C0 knots " << total.c0_knots << " ("
                               << total.c0_knots_g1 << " G1)");
  BOOST_TEST(files == 40);
  // Recorded at the default tolerances (LocalAnalysis's: 0.001 model units, 0.001 rad, 1%),
  // every file in its own unit; a change in any figure is a change of behaviour to explain.
  BOOST_TEST(total.joints == 13196);
  BOOST_TEST(total.knots == 14475);
  BOOST_TEST(total.seams == 170);
  BOOST_TEST(total.g1 == 16319);
  BOOST_TEST(total.g2 == 13930);
  BOOST_TEST(total.cusps == 53);
  BOOST_TEST(total.gaps == 131);
  BOOST_TEST(total.c0_knots == 1931);
  BOOST_TEST(total.c0_knots_g1 == 1590);
}

// Against OCCT's LocalAnalysis_CurveContinuity in G1 mode, where its definitions apply: the
// same tolerances (0.001 model units, 0.001 rad), joints that are no reversal (castel's angle
// below 90 degrees: LocalAnalysis folds angles into [0, 90]) and whose ends are regular
// (LocalAnalysis fails on a null first derivative). IsG1 and castel's G >= 1 must agree on
// every one, or the disagreement be explained by a documented OCCT behaviour (each listed).
BOOST_AUTO_TEST_CASE(g1_agrees_with_local_analysis, *boost::unit_test::precondition(castel::test::have_real_files())) {
  int compared = 0, disagree = 0, explained = 0;
  const ContinuityTolerances tol;
  const double eps_g1 = tol.angle_deg * M_PI / 180;
  for (const auto& entry : std::filesystem::directory_iterator(castel::test::real_files_dir())) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".stp" && ext != ".igs") continue;
    const occt::Model m = occt::read_model(entry.path().string());
    std::vector<Handle(Geom_BSplineCurve)> geom;
    for (const auto& mc : m.curves) geom.push_back(occt::to_occt(mc.curve));
    for (const auto& w : m.wires) {
      std::vector<ChainLink<3>> links;
      for (std::size_t i = 0; i < w.curves.size(); ++i) links.push_back({&m.curves[w.curves[i]].curve, w.reversed[i]});
      const auto joints = chain_continuity(links, w.closed);
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const JointContinuity& r = joints[j];
        if (r.G < 0 || !(r.angle_deg < 90) || r.reason.starts_with("first derivative") || r.reason.starts_with("zero"))
          continue;
        const std::size_t a = w.curves[j], b = w.curves[(j + 1) % w.curves.size()];
        const bool ra = w.reversed[j], rb = w.reversed[(j + 1) % w.curves.size()];
        const double ua = end_parameter(links[j], true), ub = end_parameter(links[(j + 1) % links.size()], false);
        try {
          LocalAnalysis_CurveContinuity la(geom[a], ua, geom[b], ub, GeomAbs_G1, 0.001, tol.position, 0.001, 0.001,
                                           eps_g1);
          if (!la.IsDone()) continue;
          ++compared;
          if (la.IsG1() != (r.G >= 1)) {
            // LocalAnalysis's CLProps takes the tangent from D2 where |D1| <= EpsNul (0.001,
            // an absolute speed in model units per parameter unit): a curve parametrised
            // slowly near its end gets the wrong tangent. Explained; anything else is not.
            const double speed_a = norm(m.curves[a].curve.derivatives(ua, 1, Extrapolation::error, ra ? Side::right : Side::left)[1]);
            const double speed_b = norm(m.curves[b].curve.derivatives(ub, 1, Extrapolation::error, rb ? Side::left : Side::right)[1]);
            const bool slow = speed_a <= 0.001 || speed_b <= 0.001;
            (slow ? explained : disagree) += 1;
            BOOST_TEST_MESSAGE(entry.path().filename().string() << " wire " << w.name << " joint " << j << ": OCCT IsG1 "
                               << la.IsG1() << " (G1Angle " << la.G1Angle() << " rad), castel G" << r.G << " (angle "
                               << r.angle_deg << " deg); |D1| " << speed_a << ", " << speed_b
                               << (slow ? ": OCCT's tangent from D2" : ": NOT EXPLAINED"));
          }
        } catch (const Standard_Failure&) {
          continue;  // LocalAnalysis throws where a tangent is not defined
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("G1 against LocalAnalysis: " << compared << " joints compared, " << explained
                     << " disagreements explained, " << disagree << " not");
  BOOST_TEST(compared == 5563);
  BOOST_TEST(explained == 6);
  BOOST_TEST(disagree == 0);
}
