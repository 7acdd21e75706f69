#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

#include "castel/bezier_degree.hpp"
#include "castel/bounding_box.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/bspline_families.hpp"
#include "castel/bspline_degree.hpp"
#include "castel/bspline_reparametrization.hpp"
#include "castel/bspline_split_join.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/knot_insertion.hpp"
#include "castel/knot_removal.hpp"
#include "support.hpp"

using namespace castel;
using castel::test::error_message;

namespace {

// A clamped B-spline over a random domain [a, a + L], L = 10^[-1, 1], with n poles in a box
// of size 10^[-2, 3]; interior knots uniform at random, a knot repeated (up to max_mult)
// with probability 1/3; weights log-uniform in [1/4, 4] when rational.
template <int D>
BSpline<D> random_bspline(std::mt19937& rng, int p, int n, bool rational, int max_mult = 1) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0), u01(0.0, 1.0);
  std::uniform_real_distribution<double> log_w(std::log(0.25), std::log(4.0));
  const double a = 2 * unit(rng), length = std::pow(10.0, unit(rng));
  const double size = std::pow(10.0, 2.5 * unit(rng) + 0.5);
  std::vector<double> interior;
  while (static_cast<int>(interior.size()) < n - p - 1) {
    const double u = a + length * (0.05 + 0.9 * u01(rng));
    int m = 1;
    while (m < max_mult && u01(rng) < 1.0 / 3) ++m;
    for (int k = 0; k < m && static_cast<int>(interior.size()) < n - p - 1; ++k) interior.push_back(u);
  }
  std::sort(interior.begin(), interior.end());
  std::vector<double> knots(static_cast<std::size_t>(p) + 1, a);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<std::size_t>(p) + 1, a + length);
  std::vector<Vec<D>> poles(static_cast<std::size_t>(n));
  for (auto& q : poles)
    for (int k = 0; k < D; ++k) q[k] = size * unit(rng);
  std::vector<double> weights;
  if (rational)
    for (int i = 0; i < n; ++i) weights.push_back(std::exp(log_w(rng)));
  return BSpline<D>(p, std::move(knots), std::move(poles), std::move(weights));
}

// A non-periodic B-spline with unclamped ends: n + p + 1 random knots (a value repeated up to
// max_mult times with probability 1/3, never at the domain ends), over a random offset and
// length as in random_bspline.
template <int D>
BSpline<D> random_unclamped_bspline(std::mt19937& rng, int p, int n, bool rational, int max_mult = 1) {
  const auto c = random_bspline<D>(rng, p, n, rational, max_mult);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<double> knots = c.knots();
  const double length = c.domain().length();
  // p knots before the domain and p after it, strictly outside.
  const std::size_t last = knots.size() - 1;
  for (std::size_t k = static_cast<std::size_t>(p); k-- > 0;) {
    knots[k] = knots[k + 1] - length * (0.1 + u01(rng)) / p;
    knots[last - k] = knots[last - k - 1] + length * (0.1 + u01(rng)) / p;
  }
  return BSpline<D>(p, std::move(knots), c.poles(), c.weights());
}

// The k-th of n + 1 evenly spaced parameters over [a, b], b itself at k = n.
double at(double a, double b, int k, int n) { return k == n ? b : a + (b - a) * k / n; }

template <int D>
double size_of(const BSpline<D>& c) {
  return bounding_box(c).diagonal();
}

// The parameters to compare curves at: `n` evenly spaced over the domain and every knot of
// either curve inside it.
template <int D>
std::vector<double> sample_parameters(const BSpline<D>& a, const BSpline<D>& b, int n = 300) {
  const Domain dom = a.domain();
  std::vector<double> t;
  for (int i = 0; i <= n; ++i) t.push_back(at(dom.first, dom.last, i, n));
  for (const auto* c : {&a, &b})
    for (double u : c->knots())
      if (dom.contains(u)) t.push_back(u);
  return t;
}

// max |a(t) - b(t)| over the samples, one-sided limits from both sides.
template <int D>
double max_deviation(const BSpline<D>& a, const BSpline<D>& b) {
  double e = 0;
  for (double t : sample_parameters(a, b))
    for (Side side : {Side::left, Side::right})
      e = std::max(e, distance(a.evaluate(t, Extrapolation::error, side),
                               b.evaluate(t, Extrapolation::error, side)));
  return e;
}

// The largest relative difference of the derivatives 1..k at t from `side`.
template <int D>
double derivative_change(const BSpline<D>& a, const BSpline<D>& b, double t, int k, Side side) {
  const auto da = a.derivatives(t, k, Extrapolation::error, side);
  const auto db = b.derivatives(t, k, Extrapolation::error, side);
  double e = 0;
  for (int j = 1; j <= k; ++j) e = std::max(e, norm(da[j] - db[j]) / std::max(norm(da[j]), 1e-300));
  return e;
}

template <int D>
int multiplicity(const BSpline<D>& c, double u) {
  return static_cast<int>(std::count(c.knots().begin(), c.knots().end(), u));
}

}  // namespace

BOOST_AUTO_TEST_CASE(knot_insertion_keeps_the_curve) {
  std::mt19937 rng(20240501);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  double worst = 0, worst_derivative = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % 5;
    const bool rational = trial % 2 == 1;
    auto check = [&](const auto& c) {
      const Domain dom = c.domain();
      const double u = dom.first + dom.length() * (0.02 + 0.96 * u01(rng));
      const int times = 1 + static_cast<int>(u01(rng) * p) % p;
      const auto r = insert_knot(c, u, times);
      BOOST_TEST(r.pole_count() == c.pole_count() + times);
      BOOST_TEST(multiplicity(r, u) == times);
      BOOST_TEST(r.is_rational() == c.is_rational());
      const double e = max_deviation(c, r) / size_of(c);
      worst = std::max(worst, e);
      BOOST_TEST(e <= 1e-13);
      // One-sided derivatives at the new knot: those of the (smooth) original there.
      for (Side side : {Side::left, Side::right}) {
        const double d = derivative_change(c, r, u, p, side);
        worst_derivative = std::max(worst_derivative, d);
        BOOST_TEST(d <= 1e-10);
      }
    };
    if (trial % 3 == 0)
      check(random_bspline<3>(rng, p, p + 1 + trial % 7, rational));
    else
      check(random_bspline<2>(rng, p, p + 1 + trial % 7, rational));
  }
  BOOST_TEST_MESSAGE("insertion: worst relative deviation " << worst << ", derivatives " << worst_derivative);
}

// A knot inserted at an existing knot raises its multiplicity; the break (degree + 1) is
// refused.
BOOST_AUTO_TEST_CASE(insertion_at_an_existing_knot) {
  const BSpline<2> c(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {{{0, 0}}, {{1, 2}}, {{2, 2}}, {{3, 0}}, {{4, 1}}});
  const auto r = insert_knot(c, 0.5, 2);
  BOOST_TEST(multiplicity(r, 0.5) == 3);
  BOOST_TEST(max_deviation(c, r) <= 1e-15 * size_of(c));
  // At multiplicity 3 = degree the curve passes through a pole.
  BOOST_TEST(distance(r.poles()[3], c.evaluate(0.5)) <= 1e-15);
  BOOST_TEST(error_message([&] { insert_knot(c, 0.5, 3); }) ==
             "times = 3 would raise the multiplicity of u = 0.5 from 1 to 4, more than degree = 3");
}

BOOST_AUTO_TEST_CASE(knot_refinement_keeps_the_curve) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 1 + trial % 4;
    auto check = [&](const auto& c) {
      const Domain dom = c.domain();
      std::vector<double> x;
      for (int k = 0; k < 1 + trial % 6; ++k) x.push_back(dom.first + dom.length() * (0.01 + 0.98 * u01(rng)));
      std::sort(x.begin(), x.end());
      const auto r = refine_knots(c, x);
      BOOST_TEST(r.pole_count() == c.pole_count() + static_cast<int>(x.size()));
      BOOST_TEST(max_deviation(c, r) <= 1e-13 * size_of(c));
      for (double u : x)
        for (Side side : {Side::left, Side::right}) BOOST_TEST(derivative_change(c, r, u, p, side) <= 1e-10);
      // The same knots one at a time give the same poles.
      auto one_by_one = c;
      for (double u : x) one_by_one = insert_knot(one_by_one, u);
      BOOST_TEST(one_by_one.knots() == r.knots());
      for (int i = 0; i < r.pole_count(); ++i)
        BOOST_TEST(distance(one_by_one.poles()[i], r.poles()[i]) <= 1e-12 * size_of(c));
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 2 + trial % 5, trial % 4 == 0));
    else
      check(random_bspline<3>(rng, p, p + 2 + trial % 5, trial % 4 == 1));
  }
  const BSpline<2> c(2, {0, 0, 0, 0.5, 1, 1, 1}, {{{0, 0}}, {{1, 2}}, {{2, 2}}, {{3, 0}}});
  BOOST_TEST(refine_knots(c, {}).knots() == c.knots());
  BOOST_TEST(error_message([&] { refine_knots(c, {0.6, 0.2}); }) ==
             "new_knots must be non-decreasing: new_knots[1] = 0.2 < new_knots[0] = 0.6");
  BOOST_TEST(error_message([&] { refine_knots(c, {0.5, 0.5}); }) ==
             "new_knots: 0.5 would have multiplicity 3 (1 existing + 2 new), more than degree = 2");
  BOOST_TEST(error_message([&] { refine_knots(c, {0.2, 1.5}); }) ==
             "new_knots[1] = 1.5 is outside the domain [0, 1]");
}

BOOST_AUTO_TEST_CASE(degree_elevation_keeps_the_curve) {
  std::mt19937 rng(11);
  double worst = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 1 + trial % 4, times = 1 + trial % 3;
    auto check = [&](const auto& c) {
      const auto e = elevate_degree(c, times);
      BOOST_TEST(e.degree() == p + times);
      const auto ci = c.interior_knots(), ei = e.interior_knots();
      BOOST_TEST_REQUIRE(ci.size() == ei.size());
      for (std::size_t k = 0; k < ci.size(); ++k) {
        BOOST_TEST(ei[k].first == ci[k].first);
        BOOST_TEST(ei[k].second == ci[k].second + times);  // continuity kept
      }
      const double dev = max_deviation(c, e) / size_of(c);
      worst = std::max(worst, dev);
      BOOST_TEST(dev <= 1e-13);
      for (const auto& [u, s] : ci)
        for (Side side : {Side::left, Side::right}) BOOST_TEST(derivative_change(c, e, u, p, side) <= 1e-10);
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 1 + trial % 6, trial % 4 == 0, p));
    else
      check(random_bspline<3>(rng, p, p + 1 + trial % 6, trial % 4 == 1, p));
  }
  BOOST_TEST_MESSAGE("elevation: worst relative deviation " << worst);
  const BSpline<2> c(2, {0, 0, 0, 1, 1, 1}, {{{0, 0}}, {{1, 2}}, {{2, 0}}});
  BOOST_TEST(error_message([&] { elevate_degree(c, -1); }) == "times = -1 must be >= 0");
}

BOOST_AUTO_TEST_CASE(removing_an_inserted_knot_restores_the_curve) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const int p = 2 + trial % 3;
    auto check = [&](const auto& c) {
      const Domain dom = c.domain();
      const double u = dom.first + dom.length() * (0.03 + 0.94 * u01(rng));
      const int times = 1 + trial % p;
      const auto r = remove_knot(insert_knot(c, u, times), u, times, 1e-9 * size_of(c));
      BOOST_TEST(r.removed == times);
      BOOST_TEST(r.error_bound <= 1e-12 * size_of(c));
      BOOST_TEST(r.curve.knots() == c.knots());
      BOOST_TEST_REQUIRE(r.curve.pole_count() == c.pole_count());
      for (int i = 0; i < c.pole_count(); ++i) {
        BOOST_TEST(distance(r.curve.poles()[i], c.poles()[i]) <= 1e-12 * size_of(c));
        if (c.is_rational()) BOOST_TEST(std::fabs(r.curve.weight(i) - c.weight(i)) <= 1e-12 * c.weight(i));
      }
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 1 + trial % 5, trial % 4 == 0));
    else
      check(random_bspline<3>(rng, p, p + 1 + trial % 5, trial % 4 == 1));
  }
}

BOOST_AUTO_TEST_CASE(a_knot_that_is_not_removable_stays) {
  // A cubic with a genuine C2 knot at 0.5: removing it moves the curve by far more than 1e-6.
  const BSpline<2> c(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {{{0, 0}}, {{1, 2}}, {{2, -1}}, {{3, 2}}, {{4, 0}}});
  const auto none = remove_knot(c, 0.5, 1, 1e-6);
  BOOST_TEST(none.removed == 0);
  BOOST_TEST(none.error_bound == 0.0);
  BOOST_TEST(none.curve.knots() == c.knots());
  BOOST_TEST(none.curve.poles() == c.poles());
  // With a large tolerance it goes, and the bound holds on a dense sample.
  const auto gone = remove_knot(c, 0.5, 1, 10.0);
  BOOST_TEST(gone.removed == 1);
  BOOST_TEST(gone.curve.pole_count() == 4);
  BOOST_TEST(max_deviation(c, gone.curve) <= gone.error_bound);
  BOOST_TEST(gone.error_bound > 1e-3);
  // One inserted copy over a genuine knot: the copy goes, the knot stays.
  const auto partial = remove_knot(insert_knot(c, 0.5, 1), 0.5, 2, 1e-9);
  BOOST_TEST(partial.removed == 1);
  BOOST_TEST(partial.curve.knots() == c.knots());
  // A rational curve: the bound holds too.
  const BSpline<2> w(3, c.knots(), c.poles(), {1, 2, 0.5, 3, 1});
  const auto wr = remove_knot(w, 0.5, 1, 100.0);
  BOOST_TEST(wr.removed == 1);
  BOOST_TEST(max_deviation(w, wr.curve) <= wr.error_bound);
  BOOST_TEST(remove_knot(w, 0.5, 1, 1e-6).removed == 0);

  BOOST_TEST(error_message([&] { remove_knot(c, 0.5, 1, -1); }) == "tolerance = -1 must be finite and >= 0");
  BOOST_TEST(error_message([&] { remove_knot(c, 0.25, 1, 1); }) == "u = 0.25 is not a knot of the curve");
  BOOST_TEST(error_message([&] { remove_knot(c, 0.5, 2, 1); }) == "times = 2 is more than the multiplicity 1 of u = 0.5");
  BOOST_TEST(error_message([&] { remove_knot(c, 0.5, 0, 1); }) == "times = 0 must be >= 1");
  BOOST_TEST(error_message([&] { remove_knot(c, 1.0, 1, 1); }) ==
             "u = 1 is an end of the domain [0, 1]: only interior knots are removed");
}

BOOST_AUTO_TEST_CASE(bezier_decomposition_reproduces_the_curve) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int p = 1 + trial % 4;
    auto check = [&](const auto& c) {
      const auto pieces = decompose_to_bezier(c);
      BOOST_TEST(pieces.size() == c.interior_knots().size() + 1);
      BOOST_TEST(pieces.front().first == c.domain().first);
      BOOST_TEST(pieces.back().last == c.domain().last);
      for (const auto& piece : pieces) {
        BOOST_TEST(piece.curve.degree() == p);
        BOOST_TEST(piece.curve.is_rational() == c.is_rational());
        for (int k = 0; k <= 20; ++k) {
          const double s = k / 20.0, t = piece.first + (piece.last - piece.first) * s;
          const Side side = k == 20 ? Side::left : Side::right;
          BOOST_TEST(distance(piece.curve.evaluate(s), c.evaluate(t, Extrapolation::clamp, side)) <=
                     1e-13 * size_of(c));
        }
      }
      const auto back = from_bezier_pieces(pieces);
      BOOST_TEST(back.degree() == p);
      BOOST_TEST(max_deviation(c, back) <= 1e-13 * size_of(c));
      for (const auto& [u, m] : back.interior_knots()) BOOST_TEST(m == p);  // the pieces meet
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 1 + trial % 6, trial % 4 == 0, p));
    else
      check(random_bspline<3>(rng, p, p + 1 + trial % 6, trial % 4 == 1, p));
  }
  // to_bspline and back: exact.
  const Bezier<3> b({{{0, 0, 0}}, {{1, 2, 3}}, {{2, -1, 0}}, {{3, 1, 1}}}, {1, 0.5, 2, 1});
  const auto bs = to_bspline(b, 2.0, 5.0);
  BOOST_TEST(bs.knots() == (std::vector<double>{2, 2, 2, 2, 5, 5, 5, 5}));
  for (int k = 0; k <= 10; ++k)
    BOOST_TEST(distance(bs.evaluate(2.0 + 0.3 * k), b.evaluate(0.1 * k)) <= 1e-14);
  const auto one = decompose_to_bezier(bs);
  BOOST_TEST(one.size() == 1u);
  BOOST_TEST(one[0].curve.poles() == b.poles());
  BOOST_TEST(one[0].curve.weights() == b.weights());
  BOOST_TEST(error_message([&] { to_bspline(b, 1.0, 1.0); }) == "last = 1 must be greater than first = 1");
}

// Pieces of different degrees, one rational, with a gap: elevation, weights 1, a break.
BOOST_AUTO_TEST_CASE(from_bezier_pieces_elevates_and_breaks) {
  const Bezier<2> line(std::vector<Vec2>{{{0, 0}}, {{1, 1}}});
  const Bezier<2> arc({{{1, 1}}, {{2, 1}}, {{2, 0}}}, {2, 1, 2});  // weights scaled below
  const Bezier<2> far({{{5, 5}}, {{6, 5}}, {{6, 6}}});
  const auto c = from_bezier_pieces<2>({{line, 0, 1}, {arc, 1, 3}, {far, 3, 4}});
  BOOST_TEST(c.degree() == 2);
  BOOST_TEST(c.is_rational());
  BOOST_TEST(c.knots() == (std::vector<double>{0, 0, 0, 1, 1, 3, 3, 3, 4, 4, 4}));
  BOOST_TEST(c.pole_count() == 8);
  for (int k = 0; k <= 10; ++k) {
    const double s = 0.1 * k;
    BOOST_TEST(distance(c.evaluate(s), line.evaluate(s)) <= 1e-15);
    BOOST_TEST(distance(c.evaluate(1 + 2 * s, Extrapolation::error, Side::left), arc.evaluate(s)) <= 1e-15);
    BOOST_TEST(distance(c.evaluate(3 + s), far.evaluate(s)) <= 1e-14);
  }
  // Elevation keeps the break at 3 (multiplicity degree + 1) and the C0 joint at 1.
  const auto e = elevate_degree(c, 1);
  BOOST_TEST(multiplicity(e, 3.0) == 4);
  BOOST_TEST(multiplicity(e, 1.0) == 3);
  BOOST_TEST(max_deviation(c, e) <= 1e-14 * size_of(c));
  // A break where the curve does not jump: one copy is removable, exactly.
  const BSpline<2> b(2, {0, 0, 0, 1, 1, 1, 2, 2, 2}, {{{0, 0}}, {{1, 1}}, {{2, 0}}, {{2, 0}}, {{3, 2}}, {{4, 0}}});
  const auto rb = remove_knot(b, 1.0, 1, 0.0);
  BOOST_TEST(rb.removed == 1);
  BOOST_TEST(rb.error_bound == 0.0);
  BOOST_TEST(multiplicity(rb.curve, 1.0) == 2);
  BOOST_TEST(max_deviation(b, rb.curve) == 0.0);
  BOOST_TEST(remove_knot(b, 1.0, 2, 1e-3).removed == 1);  // the corner stays
  BOOST_TEST(error_message([&] { from_bezier_pieces<2>({{line, 0, 1}, {arc, 1.5, 3}}); }) ==
             "pieces[1].first = 1.5 differs from pieces[0].last = 1: the ranges must be contiguous");
  BOOST_TEST(error_message([&] { from_bezier_pieces<2>({}); }) == "pieces: at least 1 is needed, got 0");
  BOOST_TEST(error_message([&] { from_bezier_pieces<2>({{line, 1, 0}}); }) ==
             "pieces[0].last = 0 must be greater than pieces[0].first = 1");
}

BOOST_AUTO_TEST_CASE(split_then_join_gives_back_the_curve) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (int trial = 0; trial < 30; ++trial) {
    const int p = 1 + trial % 4;
    auto check = [&](const auto& c) {
      const Domain dom = c.domain();
      const double t = dom.first + dom.length() * (0.05 + 0.9 * u01(rng));
      const auto [left, right] = split(c, t);
      BOOST_TEST(left.domain().first == dom.first);
      BOOST_TEST(left.domain().last == t);
      BOOST_TEST(right.domain().first == t);
      BOOST_TEST(right.domain().last == dom.last);
      for (int k = 0; k <= 20; ++k) {
        const double tl = at(dom.first, t, k, 20), tr = at(t, dom.last, k, 20);
        BOOST_TEST(distance(left.evaluate(tl), c.evaluate(tl)) <= 1e-13 * size_of(c));
        BOOST_TEST(distance(right.evaluate(tr), c.evaluate(tr)) <= 1e-13 * size_of(c));
      }
      const auto joined = join(left, right, 0.0);
      BOOST_TEST(joined.domain().first == dom.first);
      BOOST_TEST(joined.domain().last == dom.last);
      BOOST_TEST(multiplicity(joined, t) == p);
      BOOST_TEST(max_deviation(c, joined) <= 1e-13 * size_of(c));
      // segment: the middle half.
      const double a = dom.first + 0.25 * dom.length(), b = dom.first + 0.75 * dom.length();
      const auto mid = segment(c, a, b);
      for (int k = 0; k <= 20; ++k) {
        const double s = at(a, b, k, 20);
        BOOST_TEST(distance(mid.evaluate(s), c.evaluate(s)) <= 1e-13 * size_of(c));
      }
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 1 + trial % 6, trial % 4 == 0));
    else
      check(random_bspline<3>(rng, p, p + 1 + trial % 6, trial % 4 == 1));
  }
}

BOOST_AUTO_TEST_CASE(join_closes_small_gaps_and_matches_degrees) {
  const BSpline<2> a(1, {0, 0, 1, 1}, {{{0, 0}}, {{1, 0}}});
  // b: a rational quadratic starting 0.01 above a's end, over [5, 7].
  const BSpline<2> b(2, {5, 5, 5, 7, 7, 7}, {{{1, 0.01}}, {{2, 1}}, {{3, 0}}}, {2, 1, 3});
  const auto j = join(a, b, 0.02);
  BOOST_TEST(j.degree() == 2);
  BOOST_TEST(j.is_rational());
  BOOST_TEST(j.domain().first == 0.0);
  BOOST_TEST(j.domain().last == 3.0);
  BOOST_TEST(multiplicity(j, 1.0) == 2);
  BOOST_TEST(distance(j.evaluate(1.0), Vec2{{1, 0.005}}) <= 1e-15);  // the midpoint
  for (int k = 0; k <= 20; ++k) {
    const double s = k / 20.0;
    BOOST_TEST(distance(j.evaluate(s), a.evaluate(s)) <= 0.005 + 1e-15);
    BOOST_TEST(distance(j.evaluate(1 + 2 * s), b.evaluate(5 + 2 * s)) <= 0.005 + 1e-15);
  }
  BOOST_TEST(error_message([&] { join(a, b, 0.001); }) ==
             "b: its start is 0.01 away from the end of a, more than tolerance = 0.001");
  BOOST_TEST(error_message([&] { join(a, b, -1.0); }) == "tolerance = -1 must be finite and >= 0");
}

BOOST_AUTO_TEST_CASE(reverse_and_reparametrize) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const auto c = random_bspline<3>(rng, 1 + trial % 4, 3 + trial % 5 + trial % 4, trial % 2 == 1);
    const Domain dom = c.domain();
    const auto r = reverse(c);
    BOOST_TEST(r.domain().first == dom.first);
    BOOST_TEST(r.domain().last == dom.last);
    for (int k = 0; k <= 30; ++k) {
      const double t = at(dom.first, dom.last, k, 30);
      BOOST_TEST(distance(r.evaluate(t), c.evaluate(std::clamp(dom.first + dom.last - t, dom.first, dom.last))) <=
                 1e-13 * size_of(c));
    }
    const auto rr = reverse(r);
    BOOST_TEST(rr.poles() == c.poles());
    BOOST_TEST(rr.weights() == c.weights());
    for (std::size_t i = 0; i < c.knots().size(); ++i)
      BOOST_TEST(std::fabs(rr.knots()[i] - c.knots()[i]) <= 4e-16 * (std::fabs(dom.first) + std::fabs(dom.last)));
    // Chain rule: C~(s) = C(a + (s - f) k), k = (b - a) / (l - f), so C~^(j) = k^j C^(j).
    const double f = -3.0, l = 4.0, scale = dom.length() / (l - f);
    const auto m = reparametrize(c, f, l);
    BOOST_TEST(m.domain().first == f);
    BOOST_TEST(m.domain().last == l);
    for (int k = 0; k <= 10; ++k) {
      const double s = f + (l - f) * (0.05 + 0.09 * k), t = dom.first + (s - f) * scale;
      const auto dm = m.derivatives(s, 3), dc = c.derivatives(t, 3);
      double factor = 1;
      for (int j = 0; j <= 3; ++j, factor *= scale)
        BOOST_TEST(norm(dm[j] - factor * dc[j]) <= 1e-9 * (factor * norm(dc[j]) + size_of(c)));
    }
  }
  const BSpline<2> c(1, {0, 0, 1, 1}, {{{0, 0}}, {{1, 0}}});
  BOOST_TEST(error_message([&] { reparametrize(c, 2.0, 1.0); }) == "last = 1 must be greater than first = 2");
}

BOOST_AUTO_TEST_CASE(periodic_and_unclamped_curves_are_clamped_exactly) {
  // A periodic cubic over 5 distinct poles, stored unwrapped (8 poles), rational.
  const std::vector<Vec2> d{{{0, 0}}, {{2, -1}}, {{3, 1}}, {{1, 3}}, {{-1, 1}}};
  std::vector<Vec2> poles(d);
  std::vector<double> weights{1, 2, 0.5, 1.5, 1};
  for (int i = 0; i < 3; ++i) {
    poles.push_back(d[static_cast<std::size_t>(i)]);
    weights.push_back(weights[static_cast<std::size_t>(i)]);
  }
  std::vector<double> knots;
  for (int i = 0; i < 12; ++i) knots.push_back(0.5 * i);
  const BSpline<2> c(3, knots, poles, weights, true);
  const auto k = periodic_to_clamped(c);
  BOOST_TEST(!k.is_periodic());
  BOOST_TEST(k.domain().first == c.domain().first);
  BOOST_TEST(k.domain().last == c.domain().last);
  BOOST_TEST(multiplicity(k, c.domain().first) == 4);
  BOOST_TEST(multiplicity(k, c.domain().last) == 4);
  BOOST_TEST(max_deviation(c, k) <= 1e-14 * size_of(c));
  // The same knots and poles without the periodic flag: an unclamped curve.
  const BSpline<2> u(3, knots, poles, weights);
  BOOST_TEST(max_deviation(u, periodic_to_clamped(u)) <= 1e-14 * size_of(c));
  // A clamped curve comes back as it was.
  BOOST_TEST(periodic_to_clamped(k).knots() == k.knots());
  // Operations on periodic input: clamped first; a periodic curve reversed stays periodic.
  BOOST_TEST(max_deviation(c, insert_knot(c, 2.2)) <= 1e-14 * size_of(c));
  BOOST_TEST(reverse(c).is_periodic());
  BOOST_TEST(distance(reverse(c).evaluate(2.0), c.evaluate(3.5)) <= 1e-14 * size_of(c));
  BOOST_TEST(max_deviation(c, elevate_degree(c)) <= 1e-13 * size_of(c));
  const auto [l, r] = split(c, 2.5);
  BOOST_TEST(distance(l.evaluate(2.0), c.evaluate(2.0)) <= 1e-14 * size_of(c));
  BOOST_TEST(distance(r.evaluate(3.5), c.evaluate(3.5)) <= 1e-14 * size_of(c));
}

BOOST_AUTO_TEST_CASE(degree_reduction_of_an_elevated_curve_is_exact) {
  std::mt19937 rng(29);
  for (int trial = 0; trial < 20; ++trial) {
    const int p = 1 + trial % 4;
    auto check = [&](const auto& c) {
      const auto e = elevate_degree(c, 1);
      const auto r = reduce_degree(e, 1e-9 * size_of(c));
      BOOST_TEST(r.curve.degree() == p);
      BOOST_TEST(r.error_bound <= 1e-12 * size_of(c));
      BOOST_TEST(r.sampled_error <= r.error_bound + 1e-15 * size_of(c));
      BOOST_TEST(r.curve.knots() == c.knots());  // the continuity of c comes back
      BOOST_TEST(max_deviation(c, r.curve) <= 1e-12 * size_of(c));
    };
    if (trial % 2 == 0)
      check(random_bspline<2>(rng, p, p + 1 + trial % 6, trial % 4 == 0, p));
    else
      check(random_bspline<3>(rng, p, p + 1 + trial % 6, trial % 4 == 1, p));
  }
}

BOOST_AUTO_TEST_CASE(degree_reduction_of_a_genuine_cubic) {
  // A gently curved C2 cubic: samples of (t, sin t) on [0, 3] as poles.
  std::vector<Vec2> poles;
  for (int i = 0; i < 7; ++i) poles.push_back({{0.5 * i, std::sin(0.5 * i)}});
  const BSpline<2> c(3, {0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1}, poles);
  const double tolerance = 0.1;
  const auto r = reduce_degree(c, tolerance);
  BOOST_TEST(r.curve.degree() == 2);
  BOOST_TEST(r.sampled_error > 0.0);
  BOOST_TEST(r.sampled_error <= r.error_bound);
  BOOST_TEST(r.error_bound <= tolerance);
  BOOST_TEST(max_deviation(c, r.curve) <= r.error_bound);
  // Simple knots of a cubic allow C1 in a quadratic: every knot went back to multiplicity 1.
  for (const auto& [u, m] : r.curve.interior_knots()) BOOST_TEST(m == 1);
  BOOST_TEST_MESSAGE("cubic -> quadratic: bound " << r.error_bound << ", sampled " << r.sampled_error);
  // Rational: the bound holds as well.
  const BSpline<2> w(3, c.knots(), poles, {1, 1.2, 0.9, 1.1, 1, 0.8, 1});
  const auto rw = reduce_degree(w, 0.2);
  BOOST_TEST(rw.sampled_error <= rw.error_bound);
  BOOST_TEST(rw.error_bound <= 0.2);
  BOOST_TEST(max_deviation(w, rw.curve) <= rw.error_bound);
  // A single cubic piece against a tolerance it cannot meet: the bound is the Bezier one.
  const Bezier<2> b({{{0, 0}}, {{1, 3}}, {{2, -3}}, {{3, 0}}});
  const auto expected = reduce_degree(b, 2, true).error_bound.value();
  BOOST_TEST(error_message([&] { reduce_degree(to_bspline(b), 1e-3); }) ==
             "tolerance = 0.001 cannot be met by a reduction to degree 2: the error bound reached is " +
                 fmt_number(expected) + " on [0, 1]");
  BOOST_TEST(error_message([&] { reduce_degree(c, -0.5); }) == "tolerance = -0.5 must be finite and >= 0");
  BOOST_TEST(error_message([&] { reduce_degree(BSpline<2>(1, {0, 0, 1, 1}, {{{0, 0}}, {{1, 0}}}), 1.0); }) ==
             "c: degree 1 cannot be reduced");
}

BOOST_AUTO_TEST_CASE(bad_input_is_refused_by_name) {
  const BSpline<2> c(2, {0, 0, 0, 0.5, 1, 1, 1}, {{{0, 0}}, {{1, 2}}, {{2, 2}}, {{3, 0}}});
  BOOST_TEST(error_message([&] { insert_knot(c, 1.5); }) == "u = 1.5 is outside the domain [0, 1]");
  BOOST_TEST(error_message([&] { insert_knot(c, 0.0); }) ==
             "u = 0 is an end of the domain [0, 1]: knots are inserted strictly inside it");
  BOOST_TEST(error_message([&] { insert_knot(c, 0.3, 0); }) == "times = 0 must be >= 1");
  BOOST_TEST(error_message([&] { insert_knot(c, std::nan("")); }) == "u is NaN");
  BOOST_TEST(error_message([&] { insert_knot(c, 0.3, 3); }) ==
             "times = 3 would raise the multiplicity of u = 0.3 from 0 to 3, more than degree = 2");
  BOOST_TEST(error_message([&] { split(c, 1.0); }) == "t = 1 must lie strictly inside the domain (0, 1)");
  BOOST_TEST(error_message([&] { segment(c, 0.5, 0.2); }) == "[a, b] = [0.5, 0.2] must satisfy 0 <= a < b <= 1 (the domain)");
  BOOST_TEST(error_message([&] { segment(c, -0.5, 0.2); }) == "[a, b] = [-0.5, 0.2] must satisfy 0 <= a < b <= 1 (the domain)");
}

// A non-periodic curve with unclamped ends (uniform_bspline makes them) was
// taken as clamped: its end poles were read as end points and Bezier poles.
BOOST_AUTO_TEST_CASE(unclamped_curves_are_clamped_before_every_operation) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto check = [&](const auto& c) {
    const int p = c.degree();
    const Domain dom = c.domain();
    const double size = size_of(c);
    const auto pieces = decompose_to_bezier(c);
    BOOST_TEST(pieces.size() == c.interior_knots().size() + 1);
    for (const auto& piece : pieces)
      for (int k = 0; k <= 20; ++k) {
        const double s = k / 20.0, t = piece.first + (piece.last - piece.first) * s;
        const Side side = k == 20 ? Side::left : Side::right;
        BOOST_TEST(distance(piece.curve.evaluate(s), c.evaluate(t, Extrapolation::clamp, side)) <= 1e-12 * size);
      }
    BOOST_TEST(max_deviation(c, elevate_degree(c, 1)) <= 1e-12 * size);
    BOOST_TEST(max_deviation(c, from_bezier_pieces(pieces)) <= 1e-12 * size);
    if (p >= 2) {
      const auto r = reduce_degree(c, 1e3 * size);
      BOOST_TEST(r.sampled_error <= r.error_bound);
      BOOST_TEST(max_deviation(c, r.curve) <= r.error_bound);
    }
    const double t = dom.first + dom.length() * (0.1 + 0.8 * u01(rng));
    const auto [left, right] = split(c, t);
    BOOST_TEST(distance(left.evaluate(dom.first), c.evaluate(dom.first)) <= 1e-12 * size);
    BOOST_TEST(distance(right.evaluate(dom.last), c.evaluate(dom.last)) <= 1e-12 * size);
    // join: a line from c's end; c's part of the result is c.
    const auto end = c.evaluate(dom.last);
    const auto j = join(c, std::decay_t<decltype(c)>(1, {0, 0, 1, 1}, {end, end + end}), 1e-12 * size);  // the clamped end pole: c(last) to rounding
    BOOST_TEST(max_deviation(c, segment(j, dom.first, dom.last)) <= 1e-12 * size);
    BOOST_TEST(distance(j.evaluate(dom.last + 1), end + end) <= 1e-12 * size);
    const auto removed = remove_knot(insert_knot(c, t, 1), t, 1, 1e-9 * size);
    BOOST_TEST(removed.removed == 1);
    BOOST_TEST(max_deviation(c, removed.curve) <= 1e-12 * size);
  };
  check(uniform_bspline<2>(3, {{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}, {{6, 1}}}));
  check(uniform_bspline<3>(2, {{{0, 0, 1}}, {{1, 2, 0}}, {{3, 3, 3}}, {{4, 0, 1}}}));
  for (int trial = 0; trial < 30; ++trial) {
    const int p = 1 + trial % 4;
    if (trial % 2 == 0)
      check(random_unclamped_bspline<2>(rng, p, p + 2 + trial % 5, trial % 4 == 0, p));
    else
      check(random_unclamped_bspline<3>(rng, p, p + 2 + trial % 5, trial % 4 == 1, p));
  }
}

// Mirrored or mapped interior knots must stay strictly inside the domain
// (they rounded onto an end and gave it multiplicity degree + 2).
BOOST_AUTO_TEST_CASE(knots_next_to_an_end_stay_inside_under_rounding) {
  const std::vector<Vec2> poles{{{0, 0}}, {{1, 1}}, {{2, 0}}, {{3, 1}}, {{4, 0}}};
  const BSpline<2> tiny(3, {0, 0, 0, 0, 1e-17, 1, 1, 1, 1}, poles);
  const auto r = reverse(tiny);
  BOOST_TEST_REQUIRE(r.interior_knots().size() == 1u);
  // 1 - 1e-17 rounds to 1; the knot is kept one ulp inside instead, an error of 1e-16.
  BOOST_TEST(r.interior_knots()[0].first == std::nextafter(1.0, 0.0));
  for (int k = 0; k <= 20; ++k)
    BOOST_TEST(distance(r.evaluate(k / 20.0), tiny.evaluate(1 - k / 20.0)) <= 1e-14);
  // Two knots that would merge under the mirror: refused by name.
  const BSpline<2> two(3, {0, 0, 0, 0, 1e-17, 2e-17, 1, 1, 1, 1}, {{{0, 0}}, {{1, 1}}, {{2, 0}}, {{3, 1}}, {{4, 0}}, {{5, 1}}});
  BOOST_TEST(error_message([&] { reverse(two); }) ==
             "c: its knots 2e-17 and 1e-17 collapse into one value under rounding when mirrored onto [0, 1]");
  const BSpline<2> c(3, {0, 0, 0, 0, 1e-10, 1, 1, 1, 1}, poles);
  // [1e16, 1e16 + 4] holds one double inside (1e16 + 2): the knot goes there.
  const auto m = reparametrize(c, 1e16, 1e16 + 4);
  BOOST_TEST(m.knots()[4] == 1e16 + 2);
  // [1e16, 1e16 + 2] holds none: refused.
  BOOST_TEST(error_message([&] { reparametrize(c, 1e16, 1e16 + 2); }) ==
             "[first, last] = [1e+16, 10000000000000002]: knots[4] = 1e-10 of c collapses onto "
             "another knot value under rounding");
}

// The rational bound divided by the smallest weight, so weights spread over
// 300 orders of magnitude gave a bound of 5.6e299 and nothing was removed or reduced. Each pole
// is now divided by its own weight. (Weights now lie in [1e-100, 1e100], limits.hpp, and the
// operations' weights may grow a little: the spread is 180 orders.)
BOOST_AUTO_TEST_CASE(rational_bounds_with_extreme_weights) {
  const BSpline<2> c(3, {0, 0, 0, 0, 0.5, 1, 1, 1, 1}, {{{0, 0}}, {{1, 1}}, {{2, 0}}, {{3, 1}}, {{4, 0}}},
                     {1e-90, 1e90, 1, 1e90, 1e-90});
  const auto r = remove_knot(c, 0.5, 1, 1e3);
  BOOST_TEST(r.removed == 1);
  BOOST_TEST(r.error_bound <= 10.0);  // the poles lie in a box of diagonal sqrt(17)
  BOOST_TEST(max_deviation(c, r.curve) <= r.error_bound);
  const auto reduced = reduce_degree(c, 1e3);
  BOOST_TEST(reduced.error_bound <= 10.0);
  BOOST_TEST(reduced.sampled_error <= reduced.error_bound);
  BOOST_TEST(max_deviation(c, reduced.curve) <= reduced.error_bound);
}

// A periodic curve mapped onto [2^20 - 0.5, 2^20 + 0.5] was refused by
// its own constructor (the period check allowed 1e-12, the knots round by 1.2e-10).
BOOST_AUTO_TEST_CASE(periodic_curves_far_from_zero_stay_periodic) {
  const std::vector<Vec2> P{{{0, 0}}, {{1, 2}}, {{3, 3}}, {{4, 0}}, {{6, 1}}, {{7, 3}}};
  const auto c = periodic_bspline(3, P);
  const Domain dom = c.domain();
  const double first = 1048576.0 - 0.5, last = 1048576.0 + 0.5;
  const auto m = reparametrize(c, first, last);
  BOOST_TEST(m.is_periodic());
  BOOST_TEST(m.domain().first == first);
  BOOST_TEST(m.domain().last == last);
  // The knots' rounding (an ulp of 2^20 is 2.3e-10) moves the curve by about that much.
  for (int k = 0; k <= 60; ++k) {
    const double s = k / 60.0;
    BOOST_TEST(distance(m.evaluate(first + s), c.evaluate(dom.first + s * dom.length())) <= 1e-8 * size_of(c));
  }
  const auto r = reverse(m);
  BOOST_TEST(r.is_periodic());
  for (int k = 0; k <= 60; ++k) {
    const double s = k / 60.0;
    BOOST_TEST(distance(r.evaluate(first + s), m.evaluate(last - s)) <= 1e-8 * size_of(c));
  }
  // The knots outside the domain are those inside shifted by the period: it repeats to one
  // rounding, half an ulp of the largest knot (the affine map of every knot gave 1 ulp).
  for (double f : {first, 1e6 + 0.3, 12345.678, 3e9 + 0.1})
    for (double length : {1.0, 0.37, 3.3}) {
      const auto mf = reparametrize(c, f, f + length);
      for (const BSpline<2>& y : {mf, reverse(mf)}) {
        const auto& u = y.knots();
        const double half_ulp = (std::nextafter(u.back(), 2 * u.back()) - u.back()) / 2;
        const double period = u[9] - u[3];  // 6 distinct poles, degree 3
        double worst = 0;
        for (std::size_t i = 0; i + 6 < u.size(); ++i) worst = std::max(worst, std::fabs(u[i + 6] - u[i] - period));
        BOOST_TEST(worst <= half_ulp);
      }
    }
  // Across the seam the curve stays C2 (the wrapped knots keep the period).
  const auto left = m.derivatives(last, 2, Extrapolation::error, Side::left);
  const auto right = m.derivatives(first, 2, Extrapolation::error, Side::right);
  for (int j = 0; j <= 2; ++j) BOOST_TEST(distance(left[j], right[j]) <= 1e-6 * (1 + norm(left[j])));
}

// as_periodic: the unwrapped form of a periodic curve (how STEP and IGES files hold it) is
// recognised and marked periodic with its data unchanged; curves that are not are left.
BOOST_AUTO_TEST_CASE(an_unwrapped_periodic_curve_is_recognised) {
  const std::vector<Vec2> distinct{{{0, 0}}, {{2, 1}}, {{3, 3}}, {{1, 4}}, {{-1, 2}}};
  const auto periodic = periodic_bspline<2>(3, distinct, {1, 2, 0.5, 1, 3});
  const BSpline<2> unwrapped(3, periodic.knots(), periodic.poles(), periodic.weights(), false);
  const auto back = as_periodic(unwrapped);
  BOOST_REQUIRE(back.has_value());
  BOOST_TEST(back->is_periodic());
  BOOST_TEST((back->knots() == periodic.knots()));
  BOOST_TEST((back->poles() == periodic.poles()));
  BOOST_TEST((back->weights() == periodic.weights()));
  BOOST_TEST(!as_periodic(periodic).has_value());  // already periodic
  // A clamped closed curve (first pole = last) and an unclamped one whose knot intervals do
  // not repeat are not periodic curves.
  const BSpline<2> closed(2, {0, 0, 0, 0.5, 1, 1, 1}, {{{0, 0}}, {{1, 1}}, {{2, 0}}, {{0, 0}}});
  BOOST_TEST(!as_periodic(closed).has_value());
  auto knots = periodic.knots();
  knots.back() += 0.25;
  BOOST_TEST(!as_periodic(BSpline<2>(3, knots, periodic.poles(), periodic.weights(), false)).has_value());
  auto poles = periodic.poles();
  poles.back()[0] = std::nextafter(poles.back()[0], 1e9);  // one ulp: not a repeat
  BOOST_TEST(!as_periodic(BSpline<2>(3, periodic.knots(), poles, periodic.weights(), false)).has_value());
}
