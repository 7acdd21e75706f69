// GCC 12 at -O2 sees boost::function's buffer in the precondition decorator as uninitialised
// (a false positive in this file's static initialisation only).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/test/unit_test.hpp>

#include <GeomLProp_CLProps.hxx>
#include <Geom_BSplineCurve.hxx>
#include <LocalAnalysis_CurveContinuity.hxx>
#include <Standard_Failure.hxx>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "castel/curve_continuity.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/model.hpp"
#include "support_files.hpp"
#include "support_real_models.hpp"

using namespace castel;

namespace {

struct Counts {
  int joints = 0, knots = 0, seams = 0;  // measured
  int g1 = 0, g2 = 0, cusps = 0, gaps = 0;
  int c0_knots = 0, c0_knots_g1 = 0;  // knots whose multiplicity says C0 (m >= p), and of those G1 or better
  bool operator==(const Counts&) const = default;
  Counts& operator+=(const Counts& o) {
    joints += o.joints, knots += o.knots, seams += o.seams, g1 += o.g1, g2 += o.g2, cusps += o.cusps;
    gaps += o.gaps, c0_knots += o.c0_knots, c0_knots_g1 += o.c0_knots_g1;
    return *this;
  }
};

std::string describe(const Counts& c) {
  std::ostringstream s;
  s << c.joints << " joints, " << c.knots << " knots, " << c.seams << " seams; G1 " << c.g1 << ", G2 " << c.g2
    << ", cusps " << c.cusps << ", gaps " << c.gaps << "; C0 knots " << c.c0_knots << " (" << c.c0_knots_g1 << " G1)";
  return s.str();
}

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

std::vector<ChainLink<3>> links_of(const occt::Model& m, const occt::ModelWire& w) {
  std::vector<ChainLink<3>> links;
  for (std::size_t i = 0; i < w.curves.size(); ++i) links.push_back({&m.curves[w.curves[i]].curve, w.reversed[i]});
  return links;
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
  for (const auto& w : m.wires)
    for (const auto& j : chain_continuity(links_of(m, w), w.closed)) {
      ++c.joints;
      count(j, c);
    }
  return c;
}

using castel::test::real_models;
using castel::test::RealFile;

// The joint's two curve ends as LocalAnalysis takes them: OCCT curves and parameters.
struct JointEnds {
  std::size_t a, b;   // model curves in and out
  bool ra, rb;        // reversed in the wire
  double ua, ub;      // the parameters where the wire leaves a and enters b
};

JointEnds joint_ends(const occt::ModelWire& w, const std::vector<ChainLink<3>>& links, std::size_t j) {
  const std::size_t k = (j + 1) % w.curves.size();
  return {w.curves[j], w.curves[k], w.reversed[j], w.reversed[k], end_parameter(links[j], true),
          end_parameter(links[k], false)};
}

// |D1| at both ends of the joint, one-sided into the joint.
std::pair<double, double> speeds(const occt::Model& m, const JointEnds& e) {
  return {norm(m.curves[e.a].curve.derivatives(e.ua, 1, Extrapolation::error, e.ra ? Side::right : Side::left)[1]),
          norm(m.curves[e.b].curve.derivatives(e.ub, 1, Extrapolation::error, e.rb ? Side::left : Side::right)[1])};
}

bool regular(const JointContinuity& r) {
  return !r.reason.starts_with("first derivative") && !r.reason.starts_with("zero");
}

// LocalAnalysis's curvature at u: GeomLProp_CLProps with Resolution = EpsNul, as it builds
// it (RealLast where the tangent comes from D2 or D3; 0 where |D2| or sin(D1, D2) <= EpsNul).
double occt_curvature(const Handle(Geom_BSplineCurve)& c, double u, double eps_nul) {
  GeomLProp_CLProps p(c, u, 2, eps_nul);
  return p.IsTangentDefined() ? p.Curvature() : -1.0;
}

}  // namespace

// Every joint, knot and seam of every real file gets a verdict with finite values, no
// exception. The figures of each file are recorded here, and their totals.
BOOST_AUTO_TEST_CASE(every_joint_of_the_real_files, *boost::unit_test::precondition(castel::test::have_real_files())) {
  // Recorded at the default tolerances (LocalAnalysis's: 0.001 model units, 0.001 rad, 1%),
  // every file in its own unit; a change in any figure is a change of behaviour to explain.
  // joints, knots, seams, G1, G2, cusps, gaps, C0 knots (m >= p), C0 knots G1 or better.
  const std::map<std::string, Counts> recorded = {
      {"aft_closure.igs", {20, 492, 0, 502, 500, 0, 0, 6, 6}},
      {"as1_ideas_bspline.stp", {498, 156, 78, 304, 304, 0, 0, 156, 156}},
      {"as1_proe_analytic.stp", {708, 140, 0, 280, 280, 0, 0, 140, 140}},
      {"asmo_car.igs", {996, 566, 8, 298, 179, 0, 0, 565, 295}},
      {"b1_euclid.stp", {2326, 35, 3, 671, 297, 6, 38, 0, 0}},
      {"cornetta_horn.stp", {508, 316, 0, 416, 329, 4, 0, 34, 34}},
      {"deflettore_solidedge.igs", {88, 198, 0, 218, 149, 0, 0, 4, 4}},
      {"disc_2d_profile.igs", {0, 28, 14, 42, 42, 0, 0, 28, 28}},
      {"dtmb5415_hull.igs", {11, 86, 0, 83, 81, 0, 0, 6, 3}},
      {"fuselage.stp", {28, 32, 0, 16, 0, 0, 0, 32, 16}},
      {"heart_valve.igs", {62, 102, 0, 102, 102, 0, 0, 0, 0}},
      {"igesio_sample_curves.igs", {2, 12, 1, 7, 7, 0, 0, 12, 6}},
      {"io1_proe_analytic.stp", {140, 46, 0, 90, 90, 0, 0, 46, 46}},
      {"io1_theorem_bspline.stp", {140, 8, 0, 52, 52, 0, 0, 8, 8}},
      {"kcs_hull.igs", {70, 1896, 0, 1896, 1811, 0, 5, 1, 1}},
      {"key_k1_alias.stp", {310, 351, 0, 380, 263, 0, 0, 203, 199}},
      {"key_k1_catia.stp", {300, 665, 0, 700, 463, 0, 0, 337, 337}},
      {"key_k1_euclid.stp", {232, 807, 12, 844, 695, 5, 0, 22, 22}},
      {"kvlcc2_hull.igs", {58, 1560, 0, 1563, 1478, 0, 4, 0, 0}},
      {"mars_capsule.igs", {138, 142, 4, 156, 156, 0, 0, 62, 62}},
      {"napa_hull_patches.igs", {844, 0, 1, 3, 0, 0, 0, 0, 0}},
      {"nozzle_cavity.igs", {28, 20, 4, 28, 28, 0, 0, 20, 20}},
      {"occt_bearing.igs", {925, 6, 22, 90, 56, 0, 0, 0, 0}},
      {"occt_hammer.igs", {208, 3744, 0, 3746, 3745, 0, 0, 0, 0}},
      {"occt_screw.stp", {44, 24, 3, 31, 19, 0, 0, 8, 8}},
      {"onera_m6_wing.stp", {42, 191, 0, 195, 108, 0, 0, 0, 0}},
      {"onera_m6_wing_egads.igs", {46, 384, 4, 392, 226, 0, 0, 2, 2}},
      {"pro20359_face.igs", {8, 62, 0, 24, 0, 0, 0, 62, 24}},
      {"rhino_free_curves.igs", {0, 11, 0, 11, 11, 0, 0, 0, 0}},
      {"single_bspline_curve.igs", {0, 7, 0, 7, 7, 0, 0, 0, 0}},
      {"soapbox_euclid.stp", {418, 257, 0, 339, 255, 0, 0, 0, 0}},
      {"spaceship_s1_alias.stp", {432, 403, 6, 431, 403, 2, 40, 62, 62}},
      {"spaceship_s1_catia.stp", {784, 57, 0, 153, 143, 0, 16, 8, 8}},
      {"spaceship_s1_theorem.stp", {796, 344, 0, 468, 370, 0, 0, 4, 4}},
      {"splinecage.stp", {16, 27, 0, 27, 27, 0, 0, 0, 0}},
      {"strim_buc50025.igs", {28, 0, 0, 0, 0, 0, 0, 0, 0}},
      {"surf114.igs", {16, 74, 4, 74, 74, 0, 0, 74, 70}},
      {"t4m_prostep.stp", {102, 0, 2, 59, 35, 7, 0, 0, 0}},
      {"turbine_euclid.stp", {244, 177, 4, 212, 77, 1, 0, 13, 13}},
      {"ventilator_catia.stp", {1580, 1049, 0, 1411, 1175, 26, 28, 16, 16}},
  };
  Counts total;
  int files = 0;
  for (const auto& f : real_models()) {
    ++files;
    const Counts c = analyse(f.model);
    BOOST_TEST_MESSAGE(f.name << ": " << describe(c));
    const auto it = recorded.find(f.name);
    BOOST_CHECK_MESSAGE(it != recorded.end(), f.name << ": no figures recorded");
    if (it != recorded.end())
      BOOST_CHECK_MESSAGE(c == it->second, f.name << ": " << describe(c) << ", recorded " << describe(it->second));
    total += c;
  }
  BOOST_TEST_MESSAGE("total: " << describe(total));
  BOOST_TEST(files == 40);
  const Counts recorded_total{13196, 14475, 170, 16321, 14037, 51, 131, 1931, 1590};
  BOOST_CHECK_MESSAGE(total == recorded_total, "total: " << describe(total) << ", recorded " << describe(recorded_total));
}

// Against OCCT's LocalAnalysis_CurveContinuity in G1 mode, where its definitions apply: the
// same tolerances (0.001 model units, 0.001 rad), joints that are no reversal (castel's angle
// below 90 degrees: LocalAnalysis folds angles into [0, 90]) and whose ends are regular
// (LocalAnalysis fails on a null first derivative). IsG1 and castel's G >= 1 must agree on
// every one, or the disagreement be explained by a documented OCCT behaviour (each listed).
BOOST_AUTO_TEST_CASE(g1_agrees_with_local_analysis, *boost::unit_test::precondition(castel::test::have_real_files())) {
  int compared = 0, disagree = 0, explained = 0;
  int cusps = 0, cusps_regular = 0, cusps_passed = 0;  // castel's cusps at wire joints; those OCCT's IsG1 passes
  const ContinuityTolerances tol;
  const double eps_g1 = tol.angle_deg * std::numbers::pi / 180;
  for (const auto& f : real_models()) {
    const occt::Model& m = f.model;
    std::vector<Handle(Geom_BSplineCurve)> geom;
    for (const auto& mc : m.curves) geom.push_back(occt::to_occt(mc.curve));
    for (const auto& w : m.wires) {
      const auto links = links_of(m, w);
      const auto joints = chain_continuity(links, w.closed);
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const JointContinuity& r = joints[j];
        if (r.reason == "cusp: the tangent reverses") {
          // LocalAnalysis folds the angle into [0, 90] degrees: a reversal looks like G1 to it.
          // Where an end's |D1| <= EpsNul its tangent comes from D2 (see below): left out.
          const JointEnds e = joint_ends(w, links, j);
          ++cusps;
          if (const auto [speed_a, speed_b] = speeds(m, e); speed_a > 0.001 && speed_b > 0.001) {
            ++cusps_regular;
            LocalAnalysis_CurveContinuity la(geom[e.a], e.ua, geom[e.b], e.ub, GeomAbs_G1, 0.001, tol.position,
                                             0.001, 0.001, eps_g1);
            cusps_passed += la.IsDone() && la.IsG1();
          }
        }
        if (r.G < 0 || !(r.angle_deg < 90) || !regular(r)) continue;
        const JointEnds e = joint_ends(w, links, j);
        try {
          LocalAnalysis_CurveContinuity la(geom[e.a], e.ua, geom[e.b], e.ub, GeomAbs_G1, 0.001, tol.position, 0.001,
                                           0.001, eps_g1);
          if (!la.IsDone()) continue;
          ++compared;
          if (la.IsG1() != (r.G >= 1)) {
            // LocalAnalysis's CLProps takes the tangent from D2 where |D1| <= EpsNul (0.001,
            // an absolute speed in model units per parameter unit): a curve parametrised
            // slowly near its end gets the wrong tangent. Explained; anything else is not.
            const auto [speed_a, speed_b] = speeds(m, e);
            const bool slow = speed_a <= 0.001 || speed_b <= 0.001;
            (slow ? explained : disagree) += 1;
            BOOST_TEST_MESSAGE(f.name << " wire " << w.name << " joint " << j << ": OCCT IsG1 " << la.IsG1()
                               << " (G1Angle " << la.G1Angle() << " rad), castel G" << r.G << " (angle "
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
  BOOST_TEST(compared == 5564);
  BOOST_TEST(explained == 6);
  BOOST_TEST(disagree == 0);
  BOOST_TEST_MESSAGE("cusps at wire joints: " << cusps << ", " << cusps_regular << " with both |D1| > EpsNul, "
                     << cusps_passed << " of them passed by OCCT's IsG1");
  BOOST_TEST(cusps == 51);
  BOOST_TEST(cusps_regular == 46);
  BOOST_TEST(cusps_passed == cusps_regular);  // every one: the issue's "IsG1 passes all cusps"
}

namespace {

struct G2Tally {
  int joints = 0, threw = 0, threw_tangent_from_d2 = 0, threw_small_curvature = 0, not_done = 0;
  std::map<int, int> not_done_by_status;  // LocalAnalysis_StatusErrorType -> joints
  int applicable = 0;                      // castel G >= 1, no reversal, regular, both curvatures > 0
  int applicable_threw = 0, applicable_not_done = 0;
  int compared = 0, agree = 0, both_g2 = 0;
  int infinite = 0, folded = 0, measure = 0, not_explained = 0;
  double curvature_difference = 0;  // the largest |k_OCCT - k_castel| / k_castel over the compared
};

G2Tally compare_g2(double eps_nul) {
  const ContinuityTolerances tol;
  const double eps_angle = tol.angle_deg * std::numbers::pi / 180, maxlen = 10000;
  const double curvature_null = 8 * tol.position / (maxlen * maxlen), curvature_infinite = 1 / tol.position;
  G2Tally t;
  for (const auto& f : real_models()) {
    const occt::Model& m = f.model;
    std::vector<Handle(Geom_BSplineCurve)> geom;
    for (const auto& mc : m.curves) geom.push_back(occt::to_occt(mc.curve));
    for (const auto& w : m.wires) {
      const auto links = links_of(m, w);
      const auto results = chain_continuity(links, w.closed);
      for (std::size_t j = 0; j < results.size(); ++j) {
        ++t.joints;
        const JointContinuity& r = results[j];
        const bool applicable =
            r.G >= 1 && r.angle_deg < 90 && regular(r) && r.curvature_in > 0 && r.curvature_out > 0;
        t.applicable += applicable;
        const JointEnds e = joint_ends(w, links, j);
        bool done = false, occt_g2 = false;
        double variation = 0, g2_angle = 0;
        try {
          LocalAnalysis_CurveContinuity la(geom[e.a], e.ua, geom[e.b], e.ub, GeomAbs_G2, eps_nul, tol.position, 0.001,
                                           0.001, eps_angle, eps_angle, tol.curvature, maxlen);
          done = la.IsDone();
          if (done) {
            occt_g2 = la.IsG2();
            variation = la.G2CurvatureVariation();
            g2_angle = la.G2Angle();
          } else {
            ++t.not_done_by_status[static_cast<int>(la.StatusError())];
          }
        } catch (const Standard_Failure&) {
          ++t.threw;
          t.applicable_threw += applicable;
          // Which documented throw: CLProps::Normal on an infinite curvature (the tangent from
          // D2) or on one above 8 EpsC0 / Maxlen^2 (so not "not done") but at most EpsNul.
          const double ka = occt_curvature(geom[e.a], e.ua, eps_nul), kb = occt_curvature(geom[e.b], e.ub, eps_nul);
          if (ka == RealLast() || kb == RealLast())
            ++t.threw_tangent_from_d2;
          else if ((ka > curvature_null && ka <= eps_nul) || (kb > curvature_null && kb <= eps_nul))
            ++t.threw_small_curvature;
          continue;
        }
        if (!done) {
          ++t.not_done;
          t.applicable_not_done += applicable;
          continue;
        }
        if (!applicable) continue;
        ++t.compared;
        const double ka = occt_curvature(geom[e.a], e.ua, eps_nul), kb = occt_curvature(geom[e.b], e.ub, eps_nul);
        t.curvature_difference = std::max({t.curvature_difference, std::fabs(ka - r.curvature_in) / r.curvature_in,
                                           std::fabs(kb - r.curvature_out) / r.curvature_out});
        const bool castel_g2 = r.G >= 2;
        t.both_g2 += castel_g2 && occt_g2;
        if (occt_g2 == castel_g2) {
          ++t.agree;
          continue;
        }
        const double castel_angle = r.curvature_angle_deg * std::numbers::pi / 180;
        std::string why;
        if ((ka > curvature_infinite) != (kb > curvature_infinite) || (ka > curvature_infinite && occt_g2)) {
          // Curvatures above 1/EpsC0 are "infinite" to OCCT: two pass unseen, one fails.
          ++t.infinite;
          why = "OCCT classes a curvature above 1/EpsC0 as infinite";
        } else if (occt_g2 && castel_angle > std::numbers::pi / 2 && std::numbers::pi - castel_angle < eps_angle &&
                   g2_angle < eps_angle) {
          // The normals are opposite (an inflection across the joint); OCCT folds 180 to 0.
          ++t.folded;
          why = "OCCT folds the normals' angle";
        } else if (g2_angle < eps_angle && castel_angle <= eps_angle &&
                   std::fabs(variation - std::fabs(ka - kb) / std::sqrt(ka * kb)) <= 1e-9 * variation &&
                   (castel_g2 ? variation >= tol.curvature && r.curvature_vector_rel <= tol.curvature
                              : variation < tol.curvature && r.curvature_vector_rel > tol.curvature)) {
          // Same angles, same curvatures: OCCT's |k1 - k2| / sqrt(k1 k2) (magnitudes, over
          // their geometric mean) and castel's |K1 - K2| / max |K| (vectors, over the larger)
          // fall on either side of 1%.
          ++t.measure;
          why = "OCCT's |k1-k2|/sqrt(k1 k2) against castel's |K1-K2|/max|K|";
        } else {
          ++t.not_explained;
          why = "NOT EXPLAINED";
        }
        BOOST_TEST_MESSAGE(f.name << " wire " << w.name << " joint " << j << ": OCCT IsG2 " << occt_g2 << " (k "
                           << ka << ", " << kb << "; variation " << variation << ", G2Angle " << g2_angle
                           << " rad), castel G" << r.G << " (k " << r.curvature_in << ", " << r.curvature_out
                           << "; vector rel " << r.curvature_vector_rel << ", angle " << castel_angle
                           << " rad): " << why);
      }
    }
  }
  std::ostringstream statuses;
  for (const auto& [s, n] : t.not_done_by_status) statuses << " status " << s << ": " << n << ";";
  BOOST_TEST_MESSAGE("LocalAnalysis G2, EpsNul " << eps_nul << ", on " << t.joints << " wire joints: throws on "
                     << t.threw << " (" << t.threw_tangent_from_d2 << " tangent from D2, " << t.threw_small_curvature
                     << " curvature <= EpsNul), not done on " << t.not_done << " (" << statuses.str() << " )");
  BOOST_TEST_MESSAGE("  castel: " << t.applicable << " joints G1, no reversal, regular, both curvatures non-zero; of"
                     << " those OCCT throws on " << t.applicable_threw << ", is not done on " << t.applicable_not_done);
  BOOST_TEST_MESSAGE("  G2 against LocalAnalysis: " << t.compared << " compared, " << t.agree << " agree ("
                     << t.both_g2 << " G2 for both), " << t.compared - t.agree << " disagree: " << t.infinite
                     << " infinite curvature, " << t.folded << " folded normals, " << t.measure
                     << " relative measure, " << t.not_explained << " not explained; curvatures differ by "
                     << t.curvature_difference << " at most");
  return t;
}

}  // namespace

// Against LocalAnalysis_CurveContinuity in G2 mode (V7_6_3 LocalAnalysis_CurveContinuity.cxx,
// LProp_CLProps.gxx). What it computes there, at u1 and u2, from GeomLProp_CLProps built with
// Resolution = EpsNul:
// - the G1 step (IsG1: gap <= EpsC0, unit tangents' angle folded into [0, pi/2] <= EpsG1);
// - the curvatures k = |D1 x D2| / |D1|^3, RealLast where |D1| <= EpsNul (tangent from D2),
//   0 where |D2| <= EpsNul or sin(D1, D2) <= EpsNul; not done (NormalNotDefined) if either is
//   <= 8 EpsC0 / Maxlen^2; CLProps::Normal throws where k is RealLast or <= EpsNul (it
//   compares a curvature with a length resolution);
// - G2Angle: the angle of the principal normals, folded into [0, pi/2];
// - G2CurvatureVariation: |k1 - k2| / sqrt(k1 k2).
// IsG2: IsG1, then each k is classed 0 (< 8 EpsC0 / Maxlen^2), infinite (> 1/EpsC0) or finite;
// different classes fail, two 0 or two infinite pass without comparison, two finite pass
// when G2Angle < EpsG2 and the variation < Percent (both strict).
// Castel's G2 (joint_continuity.hpp): |K_out - K_in| / max |K| <= 1% on the curvature
// vectors and their angle (not folded) <= 0.001 rad. So OCCT's arguments are EpsC0 = 0.001
// (castel's position), EpsG1 = EpsG2 = 0.001 rad (castel's angle), Percent = 0.01 (castel's
// curvature: Percent is the relative curvature tolerance), EpsNul and Maxlen their defaults.
// Compared where OCCT's definitions apply: castel G >= 1 (G2 is only asked after G1), no
// reversal (angle < 90 degrees), regular ends, both castel curvatures non-zero, OCCT done
// without throwing. Every disagreement is classified by an OCCT behaviour verified here on
// its numbers; what no class covers is "not explained", and there must be none.
BOOST_AUTO_TEST_CASE(g2_agrees_with_local_analysis, *boost::unit_test::precondition(castel::test::have_real_files())) {
  // OCCT's default EpsNul, 0.001 (an absolute speed and curvature, and a sine), as the issue
  // measured; then 1e-9, so that its resolution leaves out fewer of the joints castel measures.
  // Recorded: throws, not done, compared, agree, G2 for both.
  struct Recorded {
    double eps_nul;
    int threw, not_done, compared, agree, both_g2;
  };
  for (const Recorded& want : {Recorded{0.001, 612, 7096, 1577, 1577, 992}, Recorded{1e-9, 53, 5989, 1654, 1654, 999}}) {
    const G2Tally t = compare_g2(want.eps_nul);
    BOOST_TEST(t.joints == 13196);
    BOOST_TEST(t.applicable == 1654);  // castel's: G1, no reversal, regular ends, both curvatures non-zero
    BOOST_TEST(t.threw == want.threw);
    BOOST_TEST(t.not_done == want.not_done);
    BOOST_TEST(t.compared == want.compared);
    BOOST_TEST(t.agree == want.agree);
    BOOST_TEST(t.both_g2 == want.both_g2);
    BOOST_TEST(t.agree + t.infinite + t.folded + t.measure + t.not_explained == t.compared);
    BOOST_TEST(t.not_explained == 0);
    // The same curvatures (to the rounding of two evaluations of ill-conditioned |D1 x D2|,
    // 2.4e-8 at most here): where the verdicts differ it is by definition only.
    BOOST_TEST(t.curvature_difference <= 1e-7);
  }
}

// The issue's figures (13549 wire joints, 47 cusps, 959 knots whose multiplicity says C0 of
// which 934 G1) against castel's under the definitions that could have given them: healed or
// raw reading, a cusp as an angle >= 180 - tolerance or > 179 degrees, C0 knots as m >= p or
// m == p, on every curve or on the curves of wires only. None reproduces them (nor does OCCT's
// own reading in mm with IGES curves split at C0 knots, which gives 13715 joints over unique
// wires and 1051 C0 knots; 13184 and 1623 with them whole): castel's figures are recorded.
BOOST_AUTO_TEST_CASE(the_issues_figures_reconciled, *boost::unit_test::precondition(castel::test::have_real_files())) {
  struct Figures {
    int joints = 0, free_joints = 0, cusps = 0, cusps_179 = 0;
    int c0_knots = 0, c0_knots_g1 = 0, c0_knots_exact = 0, c0_knots_in_wires = 0, c0_knots_in_wires_g1 = 0;
    bool operator==(const Figures&) const = default;
  };
  auto figures = [](const occt::Model& m) {
    Figures f;
    std::vector<bool> in_wire(m.curves.size(), false);
    for (const auto& w : m.wires) {
      for (const auto c : w.curves) in_wire[c] = true;
      for (const auto& j : chain_continuity(links_of(m, w), w.closed)) {
        ++f.joints;
        f.free_joints += w.face == 0;
        f.cusps += j.reason == "cusp: the tangent reverses";
        f.cusps_179 += j.angle_deg > 179;
      }
    }
    for (std::size_t i = 0; i < m.curves.size(); ++i)
      for (const auto& k : knot_continuity(m.curves[i].curve)) {
        if (k.multiplicity < m.curves[i].curve.degree()) continue;
        ++f.c0_knots;
        f.c0_knots_g1 += k.joint.G >= 1;
        f.c0_knots_exact += k.multiplicity == m.curves[i].curve.degree();
        f.c0_knots_in_wires += in_wire[i];
        f.c0_knots_in_wires_g1 += in_wire[i] && k.joint.G >= 1;
      }
    return f;
  };
  auto describe_figures = [](const Figures& f) {
    std::ostringstream s;
    s << f.joints << " wire joints (" << f.free_joints << " of free wires), cusps " << f.cusps << " (> 179 degrees "
      << f.cusps_179 << "); C0 knots m >= p " << f.c0_knots << " (" << f.c0_knots_g1 << " G1), m == p "
      << f.c0_knots_exact << ", in wires " << f.c0_knots_in_wires << " (" << f.c0_knots_in_wires_g1 << " G1)";
    return s.str();
  };
  Figures healed, raw;
  for (const auto& file : real_models()) {
    const Figures h = figures(file.model);
    const Figures r = figures(occt::read_model(castel::test::real_file(file.name), occt::ReadOptions{.heal = false}));
    healed.joints += h.joints, healed.free_joints += h.free_joints, healed.cusps += h.cusps, healed.cusps_179 += h.cusps_179;
    healed.c0_knots += h.c0_knots, healed.c0_knots_g1 += h.c0_knots_g1, healed.c0_knots_exact += h.c0_knots_exact;
    healed.c0_knots_in_wires += h.c0_knots_in_wires, healed.c0_knots_in_wires_g1 += h.c0_knots_in_wires_g1;
    raw.joints += r.joints, raw.free_joints += r.free_joints, raw.cusps += r.cusps, raw.cusps_179 += r.cusps_179;
    raw.c0_knots += r.c0_knots, raw.c0_knots_g1 += r.c0_knots_g1, raw.c0_knots_exact += r.c0_knots_exact;
    raw.c0_knots_in_wires += r.c0_knots_in_wires, raw.c0_knots_in_wires_g1 += r.c0_knots_in_wires_g1;
  }
  BOOST_TEST_MESSAGE("the issue: 13549 wire joints, 47 cusps; 959 C0 knots (934 G1)");
  BOOST_TEST_MESSAGE("castel, healed: " << describe_figures(healed));
  BOOST_TEST_MESSAGE("castel, raw: " << describe_figures(raw));
  const Figures want_healed{13196, 74, 51, 60, 1931, 1590, 1931, 1861, 1526};
  const Figures want_raw{11629, 68, 52, 58, 1373, 1302, 1373, 1208, 1181};
  BOOST_CHECK_MESSAGE(healed == want_healed, "healed: " << describe_figures(healed));
  BOOST_CHECK_MESSAGE(raw == want_raw, "raw: " << describe_figures(raw));
}
