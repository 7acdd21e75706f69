#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_families.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/polyline.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

// The largest |a(t) - b(t)| over the parameters `at`.
template <int D>
double deviation_at(const BSpline<D>& a, const BSpline<D>& b, const std::vector<double>& at) {
  double worst = 0;
  for (double t : at)
    for (Side side : {Side::left, Side::right})
      worst = std::max(worst, distance(a.evaluate(t, Extrapolation::error, side),
                                       b.evaluate(t, Extrapolation::error, side)));
  return worst;
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_long_straight_run_after_a_zigzag_loses_its_inner_knots) {
  // The review's case (castel convert --tol 1e-9): N zigzag points, then N collinear ones.
  // Restarting from the first knot after each removal took minutes here (N = 1000: 162 s).
  const int N = 2000;
  std::vector<Vec<2>> points;
  for (int i = 0; i < N; ++i) points.push_back({{double(i), double(i % 2)}});
  for (int i = N; i < 2 * N; ++i) points.push_back({{double(i), 0.0}});
  const BSpline<2> original = polyline(points);
  BSpline<2> c = original;
  const int removed = remove_knots_within(c, 1e-9);
  // Points N + 1 .. 2N - 2 lie inside the straight run; every zigzag corner stays.
  BOOST_TEST(removed == N - 2);
  BOOST_TEST(c.pole_count() == N + 2);
  for (std::size_t i = 0; i <= N; ++i) BOOST_TEST(distance(c.poles()[i], points[i]) == 0.0);
  // Degree 1: the largest difference of two polylines is at a knot of either.
  BOOST_TEST(deviation_at(original, c, original.knots()) <= 1e-9);
}

BOOST_AUTO_TEST_CASE(inserted_knots_go_and_genuine_ones_stay) {
  // A cubic with 6 genuine knots refined by 3000 more: every inserted knot comes back out
  // (each within rounding), none of the genuine ones (each moves the curve by > 1e-3).
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  for (bool rational : {false, true}) {
    std::vector<double> knots{0, 0, 0, 0, 1, 2, 3, 4, 5, 6, 7, 7, 7, 7};
    std::vector<Vec<3>> poles(10);
    for (auto& q : poles) q = {{10 * unit(rng), 10 * unit(rng), 10 * unit(rng)}};
    std::vector<double> weights;
    if (rational)
      for (int i = 0; i < 10; ++i) weights.push_back(0.5 + u01(rng));
    const BSpline<3> genuine(3, knots, poles, weights);
    std::vector<double> extra;
    for (int i = 0; i < 3000; ++i) {
      const double u = 7 * u01(rng);
      if (u != std::round(u)) extra.push_back(u);
    }
    std::sort(extra.begin(), extra.end());
    BSpline<3> c = refine_knots(genuine, extra);
    const double tolerance = 1e-9 * bounding_box(genuine).diagonal();
    const int removed = remove_knots_within(c, tolerance);
    BOOST_TEST(removed == static_cast<int>(extra.size()));
    BOOST_TEST(c.knots() == genuine.knots());
    std::vector<double> at;
    for (int k = 0; k <= 20000; ++k) at.push_back(7.0 * k / 20000);
    BOOST_TEST(deviation_at(genuine, c, at) <= tolerance);
    BOOST_TEST(c.is_rational() == rational);
  }
}

BOOST_AUTO_TEST_CASE(a_curve_without_removable_knots_is_left_as_it_was) {
  const std::vector<Vec<2>> P{{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}, {{6, 1}}, {{7, 3}}};
  BSpline<2> c = periodic_bspline(3, P);
  const BSpline<2> before = c;
  BOOST_TEST(remove_knots_within(c, 1e-6) == 0);
  BOOST_TEST(c.is_periodic());
  BOOST_TEST(c.knots() == before.knots());
  BOOST_TEST((c.poles() == before.poles()));
  BOOST_TEST(error_message([&] { remove_knots_within(c, -1.0); }) == "tolerance = -1 must be >= 0");
}
