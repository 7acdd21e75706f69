#include <boost/test/unit_test.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "castel/batch_evaluation.hpp"
#include "castel/bezier.hpp"
#include "castel/bspline.hpp"
#include "castel/bspline_decomposition.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

using namespace castel;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();

// The bounds asserted, in ulps of the scale (eps times it): D0 in ulps of the largest
// |pole coordinate|, derivative j in ulps of the largest |coordinate| of the j-th derivative
// over the sampled parameters. The header states the measured worst values.
constexpr double point_bound = 2, rational_point_bound = 4, derivative_bound = 16;

// Parameters for a curve: random ones in the domain, each distinct knot in it exactly and
// one ulp either side (kept in the domain).
template <int D>
std::vector<double> test_parameters(const BSpline<D>& c, std::mt19937& rng) {
  const Domain dom = c.domain();
  std::uniform_real_distribution<double> in(dom.first, dom.last);
  std::vector<double> t;
  for (int i = 0; i < 150; ++i) t.push_back(in(rng));
  t.push_back(dom.first);
  t.push_back(dom.last);
  for (const auto& [u, mult] : c.interior_knots()) {
    (void)mult;
    for (double v : {std::nextafter(u, -1e300), u, std::nextafter(u, 1e300)})
      if (dom.contains(v)) t.push_back(v);
  }
  return t;
}

struct Worst {
  double point = 0, rational_point = 0, derivative = 0;
};

// The worst errors of the batch against BSpline::derivatives (the compensated reference)
// over t, both sides, k = 3, in the units above.
template <int D>
void measure(const BSpline<D>& c, const std::vector<double>& t, Worst& worst) {
  const BSplineEvaluator<D> e(c);
  const int k = 3;
  const double size = test::pole_size(c);
  for (Side side : {Side::right, Side::left}) {
    std::vector<Vec<D>> points(t.size()), ders(t.size() * (k + 1));
    e.evaluate(t, points, Extrapolation::error, side);
    e.derivatives(t, k, ders, Extrapolation::error, side);
    std::vector<std::vector<Vec<D>>> ref;
    double scale[k + 1] = {size, 0, 0, 0};
    for (double ti : t) {
      ref.push_back(c.derivatives(ti, k, Extrapolation::error, side));
      for (int j = 1; j <= k; ++j) scale[j] = std::max(scale[j], max_abs(ref.back()[static_cast<std::size_t>(j)]));
    }
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double e0 = max_abs(points[i] - ref[i][0]) / (eps * size);
      (c.is_rational() ? worst.rational_point : worst.point) =
          std::max(c.is_rational() ? worst.rational_point : worst.point, e0);
      // The derivatives' D0 is the same polynomial by another loop: held to the same bound.
      const double d0 = max_abs(ders[i * (k + 1)] - ref[i][0]) / (eps * size);
      (c.is_rational() ? worst.rational_point : worst.point) =
          std::max(c.is_rational() ? worst.rational_point : worst.point, d0);
      for (int j = 1; j <= k; ++j) {
        const double s = std::max(scale[j], std::numeric_limits<double>::min());
        const auto J = static_cast<std::size_t>(j);
        const double err = max_abs(ders[i * (k + 1) + J] - ref[i][J]) / (eps * s);
        worst.derivative = std::max(worst.derivative, err);
      }
    }
  }
}

}  // namespace

// Random curves of degree 1..9 and 25, polynomial and rational, clamped, unclamped and
// periodic, interior knots of every multiplicity up to breaks (degree + 1), in 2D and 3D;
// on the portable SSE2 kernels and on the AVX2 (D0: FMA) ones where the CPU has them.
BOOST_AUTO_TEST_CASE(random_curves_match_the_compensated_reference) {
  const bool had_avx2 = detail::batch_evaluation_avx2();
  for (bool avx2 : {false, true}) {
  if (detail::set_batch_evaluation_avx2(avx2) != avx2) continue;  // no AVX2 here
  std::mt19937 rng(90210);
  Worst worst;
  for (int p : {1, 2, 3, 4, 5, 6, 7, 8, 9, 25})
    for (bool rational : {false, true})
      for (bool periodic : {false, true})
        for (int trial = 0; trial < 4; ++trial) {
          test::RandomBSpline options;
          options.rational = rational;
          options.periodic = periodic;
          options.breaks = !periodic;
          options.max_spans = 6;
          options.weights = {0.5, 2};
          if (trial % 2 == 0) {
            const auto c = test::random_bspline<3>(rng, p, options);
            measure(c, test_parameters(c, rng), worst);
          } else {
            const auto c = test::random_bspline<2>(rng, p, options);
            measure(c, test_parameters(c, rng), worst);
          }
        }
  BOOST_TEST_MESSAGE((avx2 ? "AVX2" : "SSE2") << ": worst D0 " << worst.point << " ulps, rational "
                                               << worst.rational_point << ", derivatives 1..3 " << worst.derivative);
  BOOST_TEST(worst.point <= point_bound);
  BOOST_TEST(worst.rational_point <= rational_point_bound);
  BOOST_TEST(worst.derivative <= derivative_bound);
  // The measure can fail: the batch is not the reference bit for bit on these curves.
  BOOST_TEST(worst.point > 0);
  }
  detail::set_batch_evaluation_avx2(had_avx2);
}

// At a break (multiplicity degree + 1) the two sides are different pieces: each side's
// batch value is that side's limit, and they differ.
BOOST_AUTO_TEST_CASE(a_break_gives_each_side_its_own_piece) {
  // Degree 2, knots 0 0 0 1 1 1 2 2 2: two Bézier pieces that do not meet (poles 2 and 3).
  const BSpline<2> c(2, {0, 0, 0, 1, 1, 1, 2, 2, 2},
                     {{{0, 0}}, {{1, 1}}, {{2, 0}}, {{5, 5}}, {{6, 3}}, {{7, 5}}});
  const BSplineEvaluator<2> e(c);
  const std::vector<double> t{1.0};
  std::vector<Vec2> left(1), right(1);
  e.evaluate(t, left, Extrapolation::error, Side::left);
  e.evaluate(t, right, Extrapolation::error, Side::right);
  BOOST_TEST(max_abs(left[0] - Vec2{{2, 0}}) <= 4 * eps * 7);
  BOOST_TEST(max_abs(right[0] - Vec2{{5, 5}}) <= 4 * eps * 7);
  std::vector<Vec2> d(2);
  e.derivatives(t, 1, d, Extrapolation::error, Side::left);
  // The left piece's end tangent 2 (P2 - P1) = (2, -2); the right piece's start 2 (P4 - P3) = (2, -4).
  BOOST_TEST(max_abs(d[1] - Vec2{{2, -2}}) <= 16 * eps * 7);
  e.derivatives(t, 1, d, Extrapolation::error, Side::right);
  BOOST_TEST(max_abs(d[1] - Vec2{{2, -4}}) <= 16 * eps * 7);
}

// The result of a parameter does not depend on its neighbours: shuffled parameters give
// the same points bit for bit, and so does the single-point call.
BOOST_AUTO_TEST_CASE(sorted_and_unsorted_parameters_give_identical_results) {
  const bool had_avx2 = detail::batch_evaluation_avx2();
  for (bool avx2 : {false, true}) {
  if (detail::set_batch_evaluation_avx2(avx2) != avx2) continue;  // no AVX2 here
  std::mt19937 rng(4242);
  for (bool rational : {false, true}) {
    test::RandomBSpline options;
    options.rational = rational;
    options.min_spans = 20;
    options.max_spans = 30;
    const auto c = test::random_bspline<3>(rng, 3, options);
    const BSplineEvaluator<3> e(c);
    std::vector<double> t(2000);
    std::uniform_real_distribution<double> in(c.domain().first, c.domain().last);
    for (double& x : t) x = in(rng);
    for (const auto& [u, mult] : c.interior_knots()) t.push_back(u), (void)mult;
    std::sort(t.begin(), t.end());
    std::vector<std::size_t> order(t.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng);
    std::vector<double> shuffled(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) shuffled[i] = t[order[i]];
    std::vector<Vec3> sorted_points(t.size()), shuffled_points(t.size());
    std::vector<Vec3> sorted_ders(3 * t.size()), shuffled_ders(3 * t.size());
    e.evaluate(t, sorted_points);
    e.evaluate(shuffled, shuffled_points);
    e.derivatives(t, 2, sorted_ders);
    e.derivatives(shuffled, 2, shuffled_ders);
    std::size_t points_differ = 0, single_differ = 0, derivatives_differ = 0;
    for (std::size_t i = 0; i < t.size(); ++i) {
      points_differ += !(shuffled_points[i] == sorted_points[order[i]]);
      single_differ += !(e.evaluate(t[i]) == sorted_points[i]);
      for (std::size_t j = 0; j < 3; ++j)
        derivatives_differ += !(shuffled_ders[3 * i + j] == sorted_ders[3 * order[i] + j]);
    }
    const char* build = avx2 ? "AVX2" : "SSE2";
    BOOST_TEST(points_differ == 0u, build << (rational ? ", rational" : ""));
    BOOST_TEST(single_differ == 0u, build << (rational ? ", rational" : ""));
    BOOST_TEST(derivatives_differ == 0u, build << (rational ? ", rational" : ""));
  }
  }
  detail::set_batch_evaluation_avx2(had_avx2);
}

// Outside the domain: the policy acts as in BSpline::evaluate, with its messages.
BOOST_AUTO_TEST_CASE(parameters_outside_the_domain_follow_the_policy) {
  std::mt19937 rng(77);
  test::RandomBSpline options;
  options.ends = test::RandomBSpline::Ends::unclamped;
  const auto c = test::random_bspline<3>(rng, 3, options);
  const BSplineEvaluator<3> e(c);
  const Domain dom = c.domain();
  const double outside = dom.last + 0.5 * dom.length();
  std::vector<Vec3> out(3);
  const std::vector<double> t{dom.first, outside, dom.last};
  const auto batch_message = test::error_message([&] { e.evaluate(t, out); });
  BOOST_TEST(batch_message == test::error_message([&] { (void)c.evaluate(outside); }));
  BOOST_TEST(batch_message.find("outside") != std::string::npos);
  const std::vector<double> nan{std::numeric_limits<double>::quiet_NaN()};
  BOOST_TEST(test::error_message([&] { e.evaluate(nan, std::span(out).first(1)); }) ==
             test::error_message([&] { (void)c.evaluate(nan[0]); }));
  // A NaN among ascending parameters (std::is_sorted would pass it) is refused, whichever
  // side, wherever it stands in the chunk, in points and in derivatives.
  for (std::size_t at : {std::size_t{3}, std::size_t{40}, std::size_t{299}}) {
    std::vector<double> run(300);
    for (std::size_t i = 0; i < run.size(); ++i) run[i] = dom.first + dom.length() * static_cast<double>(i) / 300;
    run[at] = nan[0];
    std::vector<Vec3> points(run.size()), ders(2 * run.size());
    for (Side side : {Side::right, Side::left}) {
      BOOST_TEST(test::error_message([&] { e.evaluate(run, points, Extrapolation::error, side); }) ==
                 test::error_message([&] { (void)c.evaluate(nan[0]); }));
      BOOST_TEST(test::error_message([&] { e.derivatives(run, 1, ders, Extrapolation::error, side); }) ==
                 test::error_message([&] { (void)c.evaluate(nan[0]); }));
    }
  }
  // clamp: the end point; extend: the end polynomial, by BSpline::evaluate itself.
  e.evaluate(t, out, Extrapolation::clamp);
  BOOST_TEST(max_abs(out[1] - c.evaluate(dom.last)) <= point_bound * eps * test::pole_size(c));
  e.evaluate(t, out, Extrapolation::extend);
  BOOST_TEST((out[1] == c.evaluate(outside, Extrapolation::extend)));
  std::vector<Vec3> d(3 * 4);
  e.derivatives(t, 3, d, Extrapolation::extend);
  const auto ref = c.derivatives(outside, 3, Extrapolation::extend);
  for (std::size_t j = 0; j < 4; ++j) BOOST_TEST((d[4 + j] == ref[j]));
  // Wrong buffer sizes and orders are refused, naming the argument.
  BOOST_TEST(test::error_message([&] { e.evaluate(t, std::span(out).first(2)); }) ==
             "out: 3 points are needed (one per parameter), got 2");
  BOOST_TEST(test::error_message([&] { e.derivatives(t, 2, out); }) ==
             "out: 9 vectors are needed (k + 1 = 3 per parameter), got 3");
  BOOST_TEST(test::error_message([&] { e.derivatives(t, -1, out); }) ==
             test::error_message([&] { (void)c.derivatives(0.5, -1); }));
}

// A periodic curve with extend wraps parameters into its period, as BSpline::evaluate does.
BOOST_AUTO_TEST_CASE(periodic_parameters_wrap_around) {
  std::mt19937 rng(31);
  test::RandomBSpline options;
  options.periodic = true;
  options.rational = true;
  const auto c = test::random_bspline<2>(rng, 4, options);
  const BSplineEvaluator<2> e(c);
  const Domain dom = c.domain();
  std::vector<double> t;
  for (double f : {-2.25, -0.5, 0.3, 1.7, 3.1}) t.push_back(dom.first + f * dom.length());
  std::vector<Vec2> out(t.size());
  e.evaluate(t, out, Extrapolation::extend);
  for (std::size_t i = 0; i < t.size(); ++i)
    BOOST_TEST(max_abs(out[i] - c.evaluate(t[i], Extrapolation::extend)) <=
               rational_point_bound * eps * test::pole_size(c));
  BOOST_TEST(test::error_message([&] { e.evaluate(t, out); }) ==
             test::error_message([&] { (void)c.evaluate(t[0]); }));
}

// Orders above the degree are 0; orders above 3 take the general path.
BOOST_AUTO_TEST_CASE(high_orders) {
  std::mt19937 rng(5);
  const auto c = test::random_bspline<3>(rng, 6, {});
  const BSplineEvaluator<3> e(c);
  const Domain dom = c.domain();
  const std::vector<double> t{dom.first + 0.3 * dom.length(), dom.first + 0.8 * dom.length()};
  const int k = 8;
  std::vector<Vec3> d(t.size() * (k + 1));
  e.derivatives(t, k, d);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto ref = c.derivatives(t[i], k);
    for (std::size_t j = 0; j <= static_cast<std::size_t>(k); ++j) {
      const double scale = std::max(1.0, max_abs(ref[j]));
      BOOST_TEST(max_abs(d[i * (k + 1) + j] - ref[j]) <= 64 * eps * scale, "order " << j);
    }
    BOOST_TEST(max_abs(d[i * (k + 1) + 7]) == 0.0);
    BOOST_TEST(max_abs(d[i * (k + 1) + 8]) == 0.0);
  }
}

// A Bézier curve through the same evaluator: against Bezier::evaluate and derivatives.
BOOST_AUTO_TEST_CASE(bezier_curves) {
  std::mt19937 rng(1000);
  for (int p : {1, 3, 7, 15, 25})
    for (bool rational : {false, true}) {
      const auto b = test::random_scaled_bezier<3>(rng, p, rational);
      const BSplineEvaluator<3> e(b);
      BOOST_TEST(e.piece_count() == (p + 2) / 3);
      std::vector<double> t(101);
      for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / 100;
      std::vector<Vec3> out(t.size()), d(3 * t.size());
      e.evaluate(t, out);
      e.derivatives(t, 2, d);
      const double size = test::pole_size(b);
      double worst = 0;
      for (std::size_t i = 0; i < t.size(); ++i) {
        worst = std::max(worst, max_abs(out[i] - b.evaluate(t[i])) / (eps * size));
        const auto ref = b.derivatives(t[i], 2);
        worst = std::max(worst, max_abs(d[3 * i] - ref[0]) / (eps * size));
      }
      BOOST_TEST(worst <= (rational ? rational_point_bound : point_bound), "degree " << p);
    }
}

// The AVX2 build of the kernels (where the CPU has it) against the portable SSE2 one:
// points within the bounds of each other (D0 takes FMA there, rounding Horner's steps
// once) and, optimised, not always equal, or FMA would not be in use; derivatives (AVX2
// without FMA) equal bit for bit, rational ones included.
BOOST_AUTO_TEST_CASE(avx2_and_sse2_kernels_agree) {
  const bool had_avx2 = detail::batch_evaluation_avx2();
  if (!detail::set_batch_evaluation_avx2(true)) {
    BOOST_TEST_MESSAGE("no AVX2 on this CPU: only the SSE2 kernels run");
    return;
  }
  std::mt19937 rng(2718);
  std::size_t compared = 0, derivatives_differ = 0, points_differ = 0;
  double worst_point = 0, worst_derivative = 0;
  for (int p : {1, 2, 3, 4, 5, 7, 9, 25})
    for (bool rational : {false, true})
      for (bool periodic : {false, true}) {
        test::RandomBSpline options;
        options.rational = rational;
        options.periodic = periodic;
        options.breaks = !periodic;
        options.min_spans = 10;
        options.max_spans = 20;
        options.weights = {0.5, 2};
        const auto c = test::random_bspline<3>(rng, p, options);
        const BSplineEvaluator<3> e(c);
        const double size = test::pole_size(c);
        std::vector<double> t = test_parameters(c, rng);
        std::vector<double> sorted = t;
        std::sort(sorted.begin(), sorted.end());
        for (const auto* ts : {&t, &sorted})
          for (int k : {-1, 0, 1, 2, 3, 5}) {
            const std::size_t per = k < 0 ? 1 : static_cast<std::size_t>(k) + 1;
            std::vector<Vec3> sse2(ts->size() * per), avx2(ts->size() * per);
            for (bool allow : {false, true}) {
              detail::set_batch_evaluation_avx2(allow);
              auto& out = allow ? avx2 : sse2;
              if (k < 0)
                e.evaluate(*ts, out);
              else
                e.derivatives(*ts, k, out);
            }
            // Scales: the poles' size for points, the largest |coordinate| of each order.
            std::vector<double> scale(per, size);
            for (std::size_t i = 0; i < sse2.size(); ++i)
              if (i % per > 0) scale[i % per] = std::max(scale[i % per], max_abs(sse2[i]));
            for (std::size_t i = 0; i < sse2.size(); ++i, ++compared) {
              const double ulps = max_abs(sse2[i] - avx2[i]) / (eps * std::max(scale[i % per], 1e-300));
              if (i % per == 0) {
                points_differ += !(sse2[i] == avx2[i]);
                worst_point = std::max(worst_point, ulps);
              } else {
                derivatives_differ += !(sse2[i] == avx2[i]);
                worst_derivative = std::max(worst_derivative, ulps);
              }
            }
          }
      }
  detail::set_batch_evaluation_avx2(had_avx2);
  BOOST_TEST_MESSAGE(compared << " vectors compared; points differ at " << points_differ << ", by at most "
                              << worst_point << " ulps, derivatives at " << derivatives_differ << ", by at most "
                              << worst_derivative << " ulps of their scale");
  BOOST_TEST(compared > 10000u);
#ifdef NDEBUG
  // Optimised builds (Release, -O3): GCC contracts D0's a x + c into FMA in the AVX2 build.
  // The sanitizer build (Debug, -O1) does not contract, and then the builds agree.
  BOOST_TEST(points_differ > 0u);
#endif
  BOOST_TEST(derivatives_differ == 0u);
  // Each build is within its bound of the reference, so within twice of the other.
  BOOST_TEST(worst_point <= 2 * rational_point_bound);
}

// Unsorted parameters on a curve of few pieces (a Bézier curve) are grouped by piece per
// chunk of 256: the same points bit for bit as one at a time, both sides, both builds,
// with the pieces' breaks among the parameters.
BOOST_AUTO_TEST_CASE(grouped_chunks_give_the_single_point_results) {
  const bool had_avx2 = detail::batch_evaluation_avx2();
  std::mt19937 rng(1618);
  std::size_t compared = 0, differ = 0;
  for (bool avx2 : {false, true}) {
    if (detail::set_batch_evaluation_avx2(avx2) != avx2) continue;  // no AVX2 here
    for (int p : {2, 7, 25})
      for (bool rational : {false, true}) {
        const auto b = test::random_scaled_bezier<3>(rng, p, rational);
        const BSplineEvaluator<3> e(b);
        std::uniform_real_distribution<double> in(0, 1);
        std::vector<double> t(700);
        for (double& x : t) x = in(rng);
        for (int k = 0; k <= e.piece_count(); ++k) t[static_cast<std::size_t>(40 * k)] = static_cast<double>(k) / e.piece_count();
        for (Side side : {Side::right, Side::left}) {
          std::vector<Vec3> out(t.size());
          e.evaluate(t, out, Extrapolation::error, side);
          for (std::size_t i = 0; i < t.size(); ++i, ++compared) differ += !(out[i] == e.evaluate(t[i], Extrapolation::error, side));
        }
      }
  }
  detail::set_batch_evaluation_avx2(had_avx2);
  BOOST_TEST(compared >= 8400u);
  BOOST_TEST(differ == 0u);
}

// Curves of at most 4 pieces at random parameters (AVX2 build: each lane's coefficients
// picked by a permute, horner_lanes_avx2): the single point's results bit for bit, 2D and
// 3D, rational or not, at the breaks and an ulp either side, both sides; a parameter outside
// the domain in the middle of a chunk follows the policy there, and a NaN is refused.
BOOST_AUTO_TEST_CASE(few_piece_curves_at_random_parameters_give_the_single_point_results) {
  const bool had_avx2 = detail::batch_evaluation_avx2();
  std::mt19937 rng(4669);
  std::size_t compared = 0, differ = 0;
  const auto check = [&]<int D>(const BSpline<D>& curve) {
    const BSplineEvaluator<D> e(curve);
    BOOST_TEST(e.piece_count() <= 4);
    const Domain dom = curve.domain();
    std::uniform_real_distribution<double> in(dom.first, dom.last);
    std::vector<double> t(701);  // not a multiple of 4: a tail for the single-point path
    for (double& x : t) x = in(rng);
    const double inf = std::numeric_limits<double>::infinity();
    const auto& knots = curve.knots();
    for (std::size_t k = 0, at = 10; k < knots.size() && at + 3 < t.size(); ++k, at += 7) {
      if (knots[k] < dom.first || knots[k] > dom.last) continue;
      t[at] = knots[k];
      t[at + 1] = std::nextafter(knots[k], -inf);
      t[at + 2] = std::nextafter(knots[k], inf);
    }
    for (std::size_t i = 0; i < t.size(); ++i) t[i] = std::clamp(t[i], dom.first, dom.last);
    for (Side side : {Side::right, Side::left}) {
      std::vector<Vec<D>> out(t.size());
      e.evaluate(t, out, Extrapolation::error, side);
      for (std::size_t i = 0; i < t.size(); ++i, ++compared) differ += !(out[i] == e.evaluate(t[i], Extrapolation::error, side));
    }
    // Outside the domain in the middle of a random chunk: clamp gives the end's point.
    std::vector<double> outside = t;
    outside[301] = dom.last + dom.length();
    outside[302] = dom.first - dom.length();
    std::vector<Vec<D>> out(t.size());
    e.evaluate(outside, out, Extrapolation::clamp);
    for (std::size_t i = 0; i < t.size(); ++i, ++compared)
      differ += !(out[i] == e.evaluate(outside[i], Extrapolation::clamp));
    outside[303] = std::numeric_limits<double>::quiet_NaN();
    BOOST_TEST(test::error_message([&] { e.evaluate(outside, out, Extrapolation::clamp); }) ==
               test::error_message([&] { (void)curve.evaluate(outside[303], Extrapolation::clamp); }));
  };
  for (bool avx2 : {false, true}) {
    if (detail::set_batch_evaluation_avx2(avx2) != avx2) continue;  // no AVX2 here
    for (int p : {1, 3, 5, 7, 9, 11, 12})  // 1 to 4 pieces
      for (bool rational : {false, true}) {
        check(to_bspline(test::random_scaled_bezier<3>(rng, p, rational)));
        check(to_bspline(test::random_scaled_bezier<2>(rng, p, rational)));
      }
    for (int spans : {2, 3, 4})  // cubic B-splines of 2 to 4 spans, one piece each
      for (bool rational : {false, true}) {
        test::RandomBSpline options;
        options.rational = rational;
        options.weights = {0.5, 2};
        options.min_spans = spans;
        options.max_spans = spans;
        check(test::random_bspline<3>(rng, 3, options));
      }
  }
  detail::set_batch_evaluation_avx2(had_avx2);
  BOOST_TEST(compared >= 60000u);
  BOOST_TEST(differ == 0u);
}
