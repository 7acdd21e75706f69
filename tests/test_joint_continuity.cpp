#include <boost/test/unit_test.hpp>
#include <cmath>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/joint_continuity.hpp"
#include "castel/knot_insertion.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

using D2 = std::vector<Vec2>;

// d[0..3] of a speed-changed parametrisation t -> c t: d_k times c^k.
D2 scaled_speed(D2 d, double c) {
  double f = 1;
  for (auto& v : d) {
    v = f * v;
    f *= c;
  }
  return d;
}

// The circle of radius R at angle 0, d[0..3] of R (cos t, sin t).
const D2 circle{{{2, 0}}, {{0, 2}}, {{-2, 0}}, {{0, -2}}};
// y = x^2 / 2 at x = 0: curvature 1, dK/ds = (-1, 0).
const D2 parabola{{{0, 0}}, {{1, 0}}, {{0, 1}}, {{0, 0}}};
// y = x^2 / 2 + x^3: the same curvature vector at 0, another rate (-1, 6).
const D2 cubic{{{0, 0}}, {{1, 0}}, {{0, 1}}, {{0, 6}}};
const D2 line{{{0, 0}}, {{1, 0}}, {{0, 0}}, {{0, 0}}};

}  // namespace

BOOST_AUTO_TEST_CASE(corner_and_cusp) {
  const D2 up{{{0, 0}}, {{0, 1}}, {{0, 0}}, {{0, 0}}};
  const auto corner = analyse_joint<2>(line, up);
  BOOST_TEST(corner.G == 0);
  BOOST_TEST(corner.C == 0);
  BOOST_TEST(corner.angle_deg == 90.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(corner.reason == "corner: tangents differ");
  BOOST_TEST(!corner.curvature_measured);
  // A reversal is 180 degrees, never folded to 0 as LocalAnalysis does.
  const auto cusp = analyse_joint<2>(line, reversed_derivatives<2>(line));
  BOOST_TEST(cusp.G == 0);
  BOOST_TEST(cusp.angle_deg == 180.0);
  BOOST_TEST(cusp.reason == "cusp: the tangent reverses");
  // A gap beyond the position tolerance: neither C0 nor G0.
  D2 apart = line;
  apart[0] = Vec2{{0.01, 0}};
  const auto gap = analyse_joint<2>(line, apart);
  BOOST_TEST(gap.G == -1);
  BOOST_TEST(gap.C == -1);
  BOOST_TEST(gap.gap == 0.01);
}

BOOST_AUTO_TEST_CASE(geometric_without_parametric) {
  // The same circle at twice the speed: G3, C0, speed ratio 2.
  const auto r = analyse_joint<2>(circle, scaled_speed(circle, 2));
  BOOST_TEST(r.G == 3);
  BOOST_TEST(r.C == 0);
  BOOST_TEST(*r.speed_ratio == 2.0);
  BOOST_TEST(r.curvature_in == 0.5);
  BOOST_TEST(r.curvature_out == 0.5);
  BOOST_TEST(r.curvature_rel == 0.0);
  // t -> t + t^2: D1 the same, D2 not (C1), the same circle (G3).
  D2 shifted = circle;
  shifted[2] = circle[2] + 2.0 * circle[1];
  shifted[3] = circle[3] + 6.0 * circle[2];
  const auto c1 = analyse_joint<2>(circle, shifted);
  BOOST_TEST(c1.C == 1);
  BOOST_TEST(c1.G == 3);
}

BOOST_AUTO_TEST_CASE(line_meets_a_curve_tangentially) {
  // Straight into a parabola: C1 (D1 equal), G1 with a curvature jump 0 -> 1, no exception.
  const auto r = analyse_joint<2>(line, parabola);
  BOOST_TEST(r.C == 1);
  BOOST_TEST(r.G == 1);
  BOOST_TEST(r.curvature_in == 0.0);
  BOOST_TEST(r.curvature_out == 1.0);
  BOOST_TEST(r.curvature_rel == 1.0);
  BOOST_TEST(r.curvature_measured);
  BOOST_TEST(r.reason == "straight on one side, curved on the other");
  // Two straight pieces of one line, at different speeds: G3 (K = 0 and dK/ds = 0 on both).
  const auto straight = analyse_joint<2>(line, scaled_speed(line, 3));
  BOOST_TEST(straight.G == 3);
  BOOST_TEST(straight.C == 0);
}

BOOST_AUTO_TEST_CASE(second_and_third_order) {
  // Parabola into the cubic: D1, D2 equal (C2, G2), D3 and dK/ds differ: not C3, not G3.
  const auto r = analyse_joint<2>(parabola, cubic);
  BOOST_TEST(r.C == 2);
  BOOST_TEST(r.G == 2);
  BOOST_TEST(r.curvature_rate_in == 1.0);
  BOOST_TEST(r.curvature_rate_out == std::sqrt(37.0), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(r.reason == "curvature's rate of change differs");
  // The cubic at twice the speed: G2 but not C2 (not even C1).
  const auto g2 = analyse_joint<2>(parabola, scaled_speed(cubic, 2));
  BOOST_TEST(g2.G == 2);
  BOOST_TEST(g2.C == 0);
  // The same curve on both sides: C3 and G3.
  const auto same = analyse_joint<2>(cubic, cubic);
  BOOST_TEST(same.C == 3);
  BOOST_TEST(same.G == 3);
  BOOST_TEST(same.reason.empty());
  // Curvature of the same size turning the other way: G1.
  D2 mirrored = parabola;
  mirrored[2] = -mirrored[2];
  const auto flip = analyse_joint<2>(parabola, mirrored);
  BOOST_TEST(flip.G == 1);
  BOOST_TEST(flip.curvature_rel == 0.0);
  BOOST_TEST(flip.curvature_angle_deg == 180.0);
}

BOOST_AUTO_TEST_CASE(knots_seams_and_3d) {
  // A triple knot inserted into a smooth cubic: its multiplicity says C0, the curve is one
  // polynomial on both sides: C3 and G3 from the one-sided derivatives.
  const BSpline<3> cubic3(3, {0, 0, 0, 0, 1, 1, 1, 1},
                          {Vec3{{0, 0, 0}}, Vec3{{1, 2, 0.5}}, Vec3{{3, 2, 1}}, Vec3{{4, 0, 2}}});
  const BSpline<3> tripled = insert_knot(cubic3, 0.375, 3);
  BOOST_TEST(tripled.interior_knots().front().second == 3);
  const auto r = analyse_joint<3>(tripled.derivatives(0.375, 3, Extrapolation::error, Side::left),
                                  tripled.derivatives(0.375, 3, Extrapolation::error, Side::right));
  BOOST_TEST(r.C == 3);
  BOOST_TEST(r.G == 3);
  // A closed clamped curve whose seam is a corner: end into start, G0.
  const BSpline<2> closed(2, {0, 0, 0, 1, 2, 2, 2},
                          {Vec2{{0, 0}}, Vec2{{2, 0}}, Vec2{{1, 2}}, Vec2{{0, 0}}});
  const auto seam = analyse_joint<2>(closed.derivatives(2, 3), closed.derivatives(0, 3));
  BOOST_TEST(seam.G == 0);
  BOOST_TEST(seam.gap == 0.0);
  BOOST_TEST(seam.angle_deg > 90.0);
  // A helix (cos t, sin t, t/2) and the same at speed 3: G3 (torsion included in dK/ds).
  const std::vector<Vec3> helix{{{1, 0, 0}}, {{0, 1, 0.5}}, {{-1, 0, 0}}, {{0, -1, 0}}};
  std::vector<Vec3> fast = helix;
  for (std::size_t k = 1; k < 4; ++k) fast[k] = std::pow(3.0, static_cast<double>(k)) * helix[k];
  const auto h = analyse_joint<3>(helix, fast);
  BOOST_TEST(h.G == 3);
  BOOST_TEST(h.curvature_in == 0.8, boost::test_tools::tolerance(1e-15));  // 1 / (1 + 1/4)
  // The same curvature and normal but the opposite torsion (the mirror helix, rotated so that
  // the tangents agree): G2, not G3.
  const std::vector<Vec3> mirror{{{1, 0, 0}}, {{0, 1, 0.5}}, {{-1, 0, 0}}, {{0, -1, -0.8}}};
  const auto m = analyse_joint<3>(helix, mirror);
  BOOST_TEST(m.G == 2);
}

BOOST_AUTO_TEST_CASE(verdicts_do_not_depend_on_the_parametrisation_speed) {
  // The parabola into the cubic (C2 G2, not G3) at speeds 1e-8 .. 1e8 (d_k times c^k, with a
  // non-zero d3), each side seen over a knot span 1/c wide: the same G, the same curvatures.
  for (double c : {1e-8, 1e-3, 1.0, 1e3, 1e8}) {
    const auto r = analyse_joint<2>(scaled_speed(parabola, c), scaled_speed(cubic, c), {}, 1 / c, 1 / c);
    BOOST_TEST(r.G == 2, "speed " << c);
    BOOST_TEST(r.C == 2, "speed " << c);
    BOOST_TEST(r.curvature_in == 1.0, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(parametric_order_capped_by_the_geometric_one) {
  // D2 differs by 1e-4 of |D2| (C2 at the 1e-3 derivative tolerance), all of it across the
  // tangent, where the tangential part dominates D2: the curvature differs by 10%, G1; so
  // C is 1, not 2.
  const D2 a{{{0, 0}}, {{1, 0}}, {{1000, 1}}, {{0, 0}}};
  const D2 b{{{0, 0}}, {{1, 0}}, {{1000, 1.1}}, {{0, 0}}};
  const auto r = analyse_joint<2>(a, b);
  BOOST_TEST(r.derivative_rel[2] <= 1e-3);
  BOOST_TEST(r.G == 1);
  BOOST_TEST(r.C == 1);
  // A near-reversal is named apart from a corner.
  const D2 almost{{{0, 0}}, {{-1, 0.01}}, {{0, 0}}, {{0, 0}}};
  BOOST_TEST(analyse_joint<2>(line, almost).reason == "near-cusp: the tangent almost reverses");
}

BOOST_AUTO_TEST_CASE(a_curvature_below_the_straight_floor_is_straight) {
  // An inflection: curvature 1e-11 on either side, opposite: G1 without a floor, G3 with one
  // (a bend of radius 1e11 is straight for a curve of size 100 at position 0.001: 8e-7).
  const D2 up{{{0, 0}}, {{1, 0}}, {{0, 1e-11}}, {{0, 0}}};
  const D2 down{{{0, 0}}, {{1, 0}}, {{0, -1e-11}}, {{0, 0}}};
  BOOST_TEST(analyse_joint<2>(up, down).G == 1);
  ContinuityTolerances tol;
  tol.straight_curvature = 8e-7;
  const auto r = analyse_joint<2>(up, down, tol);
  BOOST_TEST(r.G == 3);
  BOOST_TEST(r.curvature_in == 0.0);
}

BOOST_AUTO_TEST_CASE(degenerate_ends) {
  // (-t^2, 0) arriving at 0 (t < 0): C' = 0, and the direction of travel is -C'' = +x
  // (C'(t) ~ C'' t with t < 0): into the line along +x, G1, with the reason.
  const D2 singular{{{0, 0}}, {{0, 0}}, {{-2, 0}}, {{0, 0}}};
  const auto r = analyse_joint<2>(singular, line);
  BOOST_TEST(r.G == 1);
  BOOST_TEST(r.angle_deg == 0.0);
  BOOST_TEST(!r.speed_ratio.has_value());
  BOOST_TEST(r.reason.starts_with("first derivative vanishes"));
  // (t^2, 0) arriving at 0 travels along -x: into the line it turns back, a cusp; leaving
  // along (t^2, 0) after the line is G1.
  const D2 back{{{0, 0}}, {{0, 0}}, {{2, 0}}, {{0, 0}}};
  BOOST_TEST(analyse_joint<2>(back, line).reason == "cusp: the tangent reverses");
  BOOST_TEST(analyse_joint<2>(line, back).G == 1);
  // The semicubical cusp (t^2, t^3) at a knot, both sides the same polynomial: the tangent
  // reverses (C = 3 parametrically, a cusp geometrically).
  const D2 semicubical{{{0, 0}}, {{0, 0}}, {{2, 0}}, {{0, 6}}};
  const auto cusp = analyse_joint<2>(semicubical, semicubical);
  BOOST_TEST(cusp.G == 0);
  BOOST_TEST(cusp.angle_deg == 180.0);
  BOOST_TEST(cusp.reason == "cusp: the tangent reverses");
  BOOST_TEST(cusp.C == 3);
  // A zero-length curve: G0 at best.
  const D2 point{{{0, 0}}, {{0, 0}}, {{0, 0}}, {{0, 0}}};
  const auto z = analyse_joint<2>(line, point);
  BOOST_TEST(z.G == 0);
  BOOST_TEST(z.reason == "zero-length curve going out");
  BOOST_TEST(error_message([&] { analyse_joint<2>(D2{line[0]}, line); }) ==
             "in: 4 vectors are needed (the point and 3 derivatives), got 1");
  D2 bad = line;
  bad[2] = Vec2{{NAN, 0}};
  BOOST_TEST(error_message([&] { analyse_joint<2>(line, bad); }) == "out[2] is not finite");
}
