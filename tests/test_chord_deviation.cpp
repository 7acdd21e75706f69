#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "castel/bspline_decomposition.hpp"
#include "castel/chord_deviation.hpp"
#include "castel/nurbs_conics.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

using namespace castel;

namespace {

// The largest distance from the curve over [u0, u1] to [A, B], independently of the bound:
// 400 samples, then golden-section search around the best one.
template <int D>
double true_deviation(const Bezier<D>& c, double u0, double u1, const Vec<D>& A, const Vec<D>& B) {
  const int n = 400;
  const auto f = [&](double u) { return test::distance_to_segment(c.evaluate(u), A, B); };
  int best = 0;
  double worst = 0;
  for (int i = 0; i <= n; ++i) {
    const double d = f(u0 + (u1 - u0) * i / n);
    if (d > worst) worst = d, best = i;
  }
  double a = u0 + (u1 - u0) * std::max(best - 1, 0) / n, b = u0 + (u1 - u0) * std::min(best + 1, n) / n;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int k = 0; k < 60; ++k) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    (f(x1) > f(x2) ? b : a) = f(x1) > f(x2) ? x2 : x1;
  }
  return std::max(worst, f(0.5 * (a + b)));
}

// A random Bézier curve of degree p in 3D (test::random_poles), rational (test::random_weights)
// where asked: the poles drawn first, then the weights.
Bezier<3> random_bezier(std::mt19937& rng, int p, bool rational) {
  auto poles = test::random_poles<3>(rng, static_cast<std::size_t>(p + 1));
  auto weights = rational ? test::random_weights(rng, static_cast<std::size_t>(p + 1)) : std::vector<double>{};
  return Bezier<3>(std::move(poles), std::move(weights));
}

}  // namespace

BOOST_AUTO_TEST_CASE(exact_for_a_parabola_and_a_circular_arc) {
  // y = 2 * 2u(1 - u) over the chord (0,0) (2,0): the sagitta 1 at u = 1/2.
  const Bezier<2> parabola({Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{2, 0}}});
  // (Exact up to the bound's rounding allowance, 1e-12 relative.)
  BOOST_TEST(chord_deviation_bound(parabola, 0, 1, Vec2{{0, 0}}, Vec2{{2, 0}}) == 1.0,
             boost::test_tools::tolerance(2e-12));
  // The same over [0, 1/4]: a parabola's piece is a parabola, its sagitta (1/16 of the
  // height over a quarter of the chord, |C''| h^2 / 8 = 8 (1/4)^2 / 8 = 1/16).
  BOOST_TEST(chord_deviation_bound(parabola, 0, 0.25, parabola.evaluate(0), parabola.evaluate(0.25)) ==
             (1.0 / 16) * std::cos(std::atan(1.5)), boost::test_tools::tolerance(2e-12));
  // A circular arc of 90 degrees, radius 3 (a rational quadratic): the sagitta 3 (1 - cos 45°).
  const auto arc = decompose_to_bezier(nurbs_arc(Vec2{{1, 1}}, 3.0, 0.2, std::numbers::pi / 2));
  BOOST_TEST_REQUIRE(arc.size() == 1u);
  const Bezier<2>& a = arc[0].curve;
  BOOST_TEST(chord_deviation_bound(a, 0, 1, a.evaluate(0), a.evaluate(1)) == 3 * (1 - std::cos(std::numbers::pi / 4)),
             boost::test_tools::tolerance(2e-12));
  // Any sub-arc: its own sagitta r (1 - cos(half its angle)).
  const Vec2 p0 = a.evaluate(0.3), p1 = a.evaluate(0.7);
  const double half = std::asin(distance(p0, p1) / 6);
  BOOST_TEST(chord_deviation_bound(a, 0.3, 0.7, p0, p1) == 3 * (1 - std::cos(half)), boost::test_tools::tolerance(2e-12));
}

BOOST_AUTO_TEST_CASE(exact_for_a_planar_cubic_with_an_inflection) {
  // y = 3u(1 - u)(1 - 2u) over the chord (0,0) (3,0), x = 3u: an S whose two bulges are
  // 1 / (2 sqrt 3) at u = (3 -+ sqrt 3) / 6. The hull says 1 and the u(1 - u) G split 3/4;
  // the planar cubic term has the S exactly, in 2D and lifted into a tilted plane in 3D.
  const Bezier<2> s({Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, -1}}, Vec2{{3, 0}}});
  const double bulge = 1 / (2 * std::sqrt(3.0));
  BOOST_TEST(true_deviation(s, 0, 1, Vec2{{0, 0}}, Vec2{{3, 0}}) == bulge, boost::test_tools::tolerance(1e-6));
  BOOST_TEST(chord_deviation_bound(s, 0, 1, Vec2{{0, 0}}, Vec2{{3, 0}}) == bulge, boost::test_tools::tolerance(2e-12));
  const auto lift = [](const Vec2& p) { return Vec3{{p[0], 0.6 * p[1], 0.8 * p[1] + 5}}; };
  const Bezier<3> s3({lift(s.poles()[0]), lift(s.poles()[1]), lift(s.poles()[2]), lift(s.poles()[3])});
  BOOST_TEST(chord_deviation_bound(s3, 0, 1, lift(Vec2{{0, 0}}), lift(Vec2{{3, 0}})) == bulge,
             boost::test_tools::tolerance(2e-12));
}

BOOST_AUTO_TEST_CASE(beyond_the_chord_and_a_chord_of_no_length) {
  // On the line y = 0 but overshooting the chord (0,0) (1,0) to x = 1.8 (at u = 0.6): the
  // bound holds the overshoot, as the hull says: at least 0.8, at most max s_i - 1 = 2.
  const Bezier<2> folding({Vec2{{0, 0}}, Vec2{{3, 0}}, Vec2{{1, 0}}});
  const double b = chord_deviation_bound(folding, 0, 1, Vec2{{0, 0}}, Vec2{{1, 0}});
  BOOST_TEST(b >= 0.8);
  BOOST_TEST(b <= 2.0 + 1e-13);
  // A loop back to its start: the chord is a point, the bound the farthest pole from it.
  const Bezier<2> loop({Vec2{{0, 0}}, Vec2{{2, 2}}, Vec2{{-2, 2}}, Vec2{{0, 0}}});
  const double l = chord_deviation_bound(loop, 0, 1, Vec2{{0, 0}}, Vec2{{0, 0}});
  BOOST_TEST(l >= true_deviation(loop, 0, 1, Vec2{{0, 0}}, Vec2{{0, 0}}));
  BOOST_TEST(l <= std::sqrt(8.0) + 1e-13);
}

// On random curves, degrees 1 to 12, rational or not, 2D and 3D, over random parameter
// ranges: the bound is never below the true deviation, never above the control points'
// hull bound, and on short ranges within a few percent of the truth.
BOOST_AUTO_TEST_CASE(never_below_the_truth_and_close_to_it_on_short_ranges) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> short_ratios;
  for (int trial = 0; trial < 600; ++trial) {
    const int p = 1 + trial % 12;
    const bool rational = trial % 3 == 0;
    const Bezier<3> c = random_bezier(rng, p, rational);
    const double u0 = unit(rng), w = trial % 2 == 0 ? 0.01 * unit(rng) + 1e-3 : unit(rng) * (1 - u0);
    const double u1 = std::min(1.0, u0 + w);
    if (!(u1 > u0)) continue;
    const Vec3 A = c.evaluate(u0), B = c.evaluate(u1);
    const double bound = chord_deviation_bound(c, u0, u1, A, B);
    const double truth = true_deviation(c, u0, u1, A, B);
    double size = 0;
    for (const auto& q : c.poles()) size = std::max(size, distance(q, c.poles()[0]));
    BOOST_TEST(bound >= truth * (1 - 1e-9) - 1e-15 * size, "trial " << trial);
    // The hull: the farthest control point of the piece from the chord.
    const auto h = c.homogeneous();
    const auto part = restrict_homogeneous<3>(std::span<const Vec<4>>(h), u0, u1);
    double hull = 0;
    for (const auto& q : part) hull = std::max(hull, test::distance_to_segment(Vec3{{q[0] / q[3], q[1] / q[3], q[2] / q[3]}}, A, B));
    BOOST_TEST(bound <= hull * (1 + 1e-9) + 1e-13 * size, "trial " << trial);
    if (trial % 2 == 0 && p >= 2 && truth > 1e-9 * size) short_ratios.push_back(bound / truth);
  }
  std::sort(short_ratios.begin(), short_ratios.end());
  BOOST_TEST_REQUIRE(short_ratios.size() > 200u);
  const double median = short_ratios[short_ratios.size() / 2], p90 = short_ratios[short_ratios.size() * 9 / 10];
  BOOST_TEST_MESSAGE("bound / truth on short ranges: median " << median << ", p90 " << p90 << ", worst "
                                                              << short_ratios.back());
  BOOST_TEST(median <= 1.02);
  BOOST_TEST(p90 <= 1.1);
}

// Degrees 13 to 20: the bound's loops run on a degree fixed at compile time up to 15 and
// read at run time past it; both are bounds, the refined one too, and the restriction into a
// span is the one into a vector.
BOOST_AUTO_TEST_CASE(degrees_past_the_fixed_loops) {
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 80; ++trial) {
    const int p = 13 + trial % 8;
    const bool rational = trial % 2 == 0;
    const Bezier<3> c = random_bezier(rng, p, rational);
    const double u0 = 0.9 * unit(rng), u1 = u0 + 0.1 * unit(rng) + 1e-3;
    const Vec3 A = c.evaluate(u0), B = c.evaluate(u1);
    const double truth = true_deviation(c, u0, u1, A, B);
    const double bound = chord_deviation_bound(c, u0, u1, A, B);
    BOOST_TEST(bound >= truth * (1 - 1e-9), "trial " << trial);
    const auto h = c.homogeneous();
    const auto part = restrict_homogeneous<3>(std::span<const Vec<4>>(h), u0, u1);
    std::vector<Vec<4>> into(part.size());
    restrict_homogeneous<3>(std::span<const Vec<4>>(h), u0, u1, std::span<Vec<4>>(into));
    BOOST_TEST((into == part), "trial " << trial);
    const double refined = chord_deviation_bound<3>(std::span<const Vec<4>>(part), A, B, 0.5 * bound, 4);
    BOOST_TEST(refined >= truth * (1 - 1e-9), "trial " << trial);
    BOOST_TEST(refined <= bound * (1 + 1e-12), "trial " << trial);
  }
}

// The fixed-degree halvings at 1/2 (degrees 4 to 15): the quarters' (summed level by level,
// scaled by 2^-r) keep the median short part's bound within 2% of the truth (1% measured; a
// 10% looser quarter puts it at 5% or more), and refine's bring long parts' bounds, loose by up to 12%
// without it, to within 1% of the truth when asked to reach it (0.3% measured).
BOOST_AUTO_TEST_CASE(fixed_degree_halvings_stay_tight) {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int p = 4; p <= 15; ++p) {
    std::vector<double> ratios;
    const int curves = 12;
    for (int k = 0; k < curves; ++k) {
      const Bezier<3> c(test::random_poles<3>(rng, static_cast<std::size_t>(p + 1)));
      const auto h = c.homogeneous();
      {
        const double u0 = 0.9 * unit(rng), u1 = u0 + 0.05 + 0.05 * unit(rng);
        const Vec3 A = c.evaluate(u0), B = c.evaluate(u1);
        const double truth = true_deviation(c, u0, u1, A, B), bound = chord_deviation_bound(c, u0, u1, A, B);
        BOOST_TEST(bound >= truth * (1 - 1e-9), "degree " << p << " curve " << k);
        ratios.push_back(bound / truth);
      }
      const double u0 = 0.5 * unit(rng), u1 = u0 + 0.3 + 0.2 * unit(rng);
      const Vec3 A = c.evaluate(u0), B = c.evaluate(u1);
      const double truth = true_deviation(c, u0, u1, A, B);
      const auto part = restrict_homogeneous<3>(std::span<const Vec<4>>(h), u0, u1);
      const double refined = chord_deviation_bound<3>(std::span<const Vec<4>>(part), A, B, truth, 4);
      BOOST_TEST(refined >= truth * (1 - 1e-9), "degree " << p << " curve " << k);
      BOOST_TEST(refined <= truth * 1.01, "degree " << p << " curve " << k);
    }
    std::nth_element(ratios.begin(), ratios.begin() + curves / 2, ratios.end());
    BOOST_TEST_MESSAGE("degree " << p << " median " << ratios[curves / 2]);
    BOOST_TEST(ratios[curves / 2] <= 1.02, "degree " << p);
  }
}

// Equal weights other than 1 (a polynomial curve written with w = 3): the same curve, so the
// same bound as with w = 1, through each term that takes the constant weight out of its
// divisions (the ratio of quadratics, the planar cubic, the quarters), in 2D and 3D.
BOOST_AUTO_TEST_CASE(equal_weights_other_than_one_give_the_same_bound) {
  const auto weighted = []<int D>(const std::vector<Vec<D>>& poles, double w) {
    std::vector<Vec<D + 1>> h(poles.size());
    for (std::size_t i = 0; i < poles.size(); ++i) {
      for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) h[i][k] = w * poles[i][k];
      h[i][static_cast<std::size_t>(D)] = w;
    }
    return h;
  };
  // The parabola (sagitta 1) and the S (bulges 1 / (2 sqrt 3)) of the tests above.
  const std::vector<Vec2> parabola = {Vec2{{0, 0}}, Vec2{{1, 2}}, Vec2{{2, 0}}};
  const std::vector<Vec2> s = {Vec2{{0, 0}}, Vec2{{1, 1}}, Vec2{{2, -1}}, Vec2{{3, 0}}};
  for (const double w : {1.0, 3.0, 0.25}) {
    const auto hp = weighted.operator()<2>(parabola, w), hs = weighted.operator()<2>(s, w);
    BOOST_TEST(chord_deviation_bound<2>(std::span<const Vec3>(hp), Vec2{{0, 0}}, Vec2{{2, 0}}) == 1.0,
               boost::test_tools::tolerance(2e-12));
    BOOST_TEST(chord_deviation_bound<2>(std::span<const Vec3>(hs), Vec2{{0, 0}}, Vec2{{3, 0}}) ==
                   1 / (2 * std::sqrt(3.0)), boost::test_tools::tolerance(2e-12));
  }
  // Random polynomial curves of degrees 3 (twisted: no planar term) to 9 over all of [0, 1],
  // where the quarters are tighter than the rest.
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 40; ++trial) {
    const auto poles = test::random_poles<3>(rng, static_cast<std::size_t>(4 + trial % 7));
    const auto h1 = weighted.operator()<3>(poles, 1.0), h3 = weighted.operator()<3>(poles, 3.0);
    const double b1 = chord_deviation_bound<3>(std::span<const Vec<4>>(h1), poles.front(), poles.back());
    const double b3 = chord_deviation_bound<3>(std::span<const Vec<4>>(h3), poles.front(), poles.back());
    BOOST_TEST(b3 == b1, boost::test_tools::tolerance(1e-12));
  }
}

// split_homogeneous: its left part is restrict_homogeneous over [0, u] bit for bit, its right
// part restrict_homogeneous over [u, 1] to rounding, and the two meet at the curve's point;
// degrees 1 to 20 (fixed loops and run-time ones), rational or not, u = 1 included.
BOOST_AUTO_TEST_CASE(split_is_the_two_restrictions) {
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 120; ++trial) {
    const int p = 1 + trial % 20;
    const Bezier<3> c = random_bezier(rng, p, trial % 2 != 0);
    const auto h = c.homogeneous();
    const double u = trial % 10 == 9 ? 1.0 : 0.02 + 0.96 * unit(rng);
    std::vector<Vec<4>> left(h.size()), right(h.size());
    split_homogeneous<3>(std::span<const Vec<4>>(h), u, std::span<Vec<4>>(left), std::span<Vec<4>>(right));
    BOOST_TEST((left == restrict_homogeneous<3>(std::span<const Vec<4>>(h), 0.0, u)), "trial " << trial);
    const auto expected = restrict_homogeneous<3>(std::span<const Vec<4>>(h), u, 1.0);
    double size = 0;
    for (const auto& q : h) size = std::max(size, norm(q));
    double off = 0;
    for (std::size_t i = 0; i < h.size(); ++i) off = std::max(off, norm(right[i] - expected[i]));
    BOOST_TEST(off <= 1e-13 * size, "trial " << trial);
    BOOST_TEST(norm(right.front() - left.back()) == 0.0, "trial " << trial);
    const Vec3 at = c.evaluate(u);
    BOOST_TEST(distance(Vec3{{right[0][0] / right[0][3], right[0][1] / right[0][3], right[0][2] / right[0][3]}}, at) <=
                   1e-12 * (1 + norm(at)), "trial " << trial);
  }
}

// chord_hull_bound: never below either bound (the tessellation skips a part whose hull bound
// is no larger than the maximum so far, and must get the same maximum), the farthest pole's
// distance to the segment plus the rounding allowance, and infinity for a chord of no length.
// Degrees 1 to 20, rational or not, chords at the part's ends and off them.
BOOST_AUTO_TEST_CASE(the_hull_bound_is_never_below_the_bound) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 240; ++trial) {
    const int p = 1 + trial % 20;
    const Bezier<3> c = random_bezier(rng, p, trial % 3 == 0);
    const auto h = c.homogeneous();
    const double u0 = 0.5 * unit(rng), u1 = u0 + (trial % 2 ? 0.01 : 0.5) * unit(rng) + 1e-3;
    const auto part = restrict_homogeneous<3>(std::span<const Vec<4>>(h), u0, u1);
    const std::span<const Vec<4>> s(part);
    Vec3 A = c.evaluate(u0), B = c.evaluate(u1);
    if (trial % 4 == 3) B = B + Vec3{{0.1, -0.2, 0.05}} * distance(A, B);  // off the part's end
    const double hull = chord_hull_bound<3>(s, A, B);
    BOOST_TEST(hull >= chord_deviation_bound<3>(s, A, B), "trial " << trial);
    BOOST_TEST(hull >= chord_deviation_bound<3>(s, A, B, 0.0, 4), "trial " << trial);
    double farthest = 0;
    for (const auto& q : part)
      farthest = std::max(farthest, test::distance_to_segment(Vec3{{q[0] / q[3], q[1] / q[3], q[2] / q[3]}}, A, B));
    double size = 0;
    for (const auto& q : c.poles()) size = std::max(size, norm(q));
    BOOST_TEST(hull >= farthest, "trial " << trial);
    BOOST_TEST(hull <= farthest * (1 + 1e-12) + 1e-12 * size, "trial " << trial);
  }
  const std::vector<Vec<4>> line{Vec<4>{{0, 0, 0, 1}}, Vec<4>{{1, 1, 0, 1}}};
  BOOST_TEST(std::isinf(chord_hull_bound<3>(std::span<const Vec<4>>(line), Vec3{{0, 0, 0}}, Vec3{{0, 0, 0}})));
}

// A planar cubic part known to stray past refine_above by its own planar split is not halved
// (no halving could pass it): the refined bound is the whole one, and still above the truth,
// for a part planar to within the split's 1e-3 (here 1e-5 of its size). This checks the
// contract only: the halves' bounds of such a part are no lower than the whole's, so the
// skip saves time without changing the value.
BOOST_AUTO_TEST_CASE(a_planar_cubic_past_refine_above_is_not_halved) {
  const Bezier<3> s({Vec3{{0, 0, 0}}, Vec3{{1, 2, 3e-5}}, Vec3{{2, -2, -3e-5}}, Vec3{{3, 0, 0}}});  // an S
  const auto h = s.homogeneous();
  const std::span<const Vec<4>> part(h);
  const Vec3 A{{0, 0, 0}}, B{{3, 0, 0}};
  const double truth = true_deviation(s, 0, 1, A, B), whole = chord_deviation_bound<3>(part, A, B);
  BOOST_TEST(whole >= truth);
  BOOST_TEST(whole <= truth * (1 + 1e-4));
  const double refined = chord_deviation_bound<3>(part, A, B, 0.9 * truth, 4);
  BOOST_TEST(refined == whole);
  BOOST_TEST(refined >= truth);
}
