// GCC 12 at -O2 sees boost::function's buffer in the precondition decorator as uninitialised
// (a false positive in this file's static initialisation only).
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <boost/test/unit_test.hpp>

#include <GCPnts_QuasiUniformDeflection.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pnt.hxx>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <numbers>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/nurbs_conics.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/model.hpp"
#include "castel/tessellation.hpp"
#include "support.hpp"
#include "support_files.hpp"
#include "support_real_models.hpp"

using namespace castel;
using castel::test::distance_to_segment;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <int D>
bool same_bits(const Vec<D>& a, const Vec<D>& b) {
  for (int k = 0; k < D; ++k)
    if (!same_bits(a[k], b[k])) return false;
  return true;
}

// Vertex i is the curve's point (tessellation.hpp): the kernel's own at a forced vertex, bit
// for bit, elsewhere within 4 (degree + 2) ulps of the largest coordinate (de Casteljau on
// the Bézier pieces against the compensated evaluate).
template <int D>
bool vertex_on_curve(const BSpline<D>& c, const Tessellation<D>& t, std::size_t i) {
  const Vec<D> p = c.evaluate(t.params[i]);
  if (std::binary_search(t.forced.begin(), t.forced.end(), i)) return same_bits(t.points[i], p);
  double coordinate = 0;
  for (const auto& q : c.poles())
    for (double x : q.c) coordinate = std::max(coordinate, std::abs(x));
  return distance(t.points[i], p) <= 4.0 * (c.degree() + 2) * std::numeric_limits<double>::epsilon() * coordinate;
}

// ---------------------------------------------------------------------------------------
// The true deviation of a chord, measured without the certificate: the largest distance from
// the curve over [t0, t1] to the segment a b (the chord, not its line: a curve that runs past
// an end of its chord deviates by how far it runs past).

// Samples at 64 equal parameter steps, then golden-section maximisation on the two steps
// around each of the two largest local maxima of the samples (40 iterations shrink the bracket
// to 2e-8 of a step). What it can miss: a bump narrower than a step between two samples that
// are both below the largest sample by more than the bump's height; with 64 samples per
// segment of a chord tolerance, where the curve is smooth at the scale of the segment, none.
constexpr int kSamples = 64;

template <int D, class CurveAt>
double true_deviation(const CurveAt& curve_at, double t0, double t1, const Vec<D>& a, const Vec<D>& b) {
  const auto d = [&](double t) { return distance_to_segment(curve_at(t), a, b); };
  std::array<double, kSamples + 1> s{};
  const double h = (t1 - t0) / kSamples;
  const auto t_at = [&](int k) { return k == kSamples ? t1 : t0 + k * h; };
  s[0] = distance_to_segment(a, a, b), s[kSamples] = distance_to_segment(b, a, b);
  for (int k = 1; k < kSamples; ++k) s[static_cast<std::size_t>(k)] = d(t_at(k));
  int first = -1, second = -1;  // the two largest interior local maxima
  for (int k = 1; k < kSamples; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (s[i] < s[i - 1] || s[i] < s[i + 1]) continue;
    if (first < 0 || s[i] > s[static_cast<std::size_t>(first)]) {
      second = first, first = k;
    } else if (second < 0 || s[i] > s[static_cast<std::size_t>(second)]) {
      second = k;
    }
  }
  double best = *std::max_element(s.begin(), s.end());
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (const int k : {first, second}) {
    if (k < 0) continue;
    double lo = t_at(k - 1), hi = t_at(k + 1);
    double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
    double f1 = d(x1), f2 = d(x2);
    for (int it = 0; it < 40; ++it) {
      if (f1 > f2) {
        hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = d(x1);
      } else {
        lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = d(x2);
      }
    }
    best = std::max({best, f1, f2});
  }
  return best;
}

// The slack of a measured distance against a tolerance or a bound: the measurement's own
// rounding (a few ulps of the coordinates, evaluated by another evaluator than castel's).
double measurement_slack(double size) { return 1e-12 * size; }

// ---------------------------------------------------------------------------------------
// Statistics, nearest rank: the q-quantile of n values is the ceil(q n)-th smallest.

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

// ---------------------------------------------------------------------------------------
// The real files' B-spline edges.

using castel::test::real_models;
using castel::test::RealFile;

// The model curves of the 40 real files whose source is Geom_BSplineCurve, read by read_model
// with its defaults (healing on; IGES B-splines whole): 7784. (Issue 7 counts 8315: another
// count of edges, e.g. with IGES B-splines split at their C0 knots; its OCCT figures agree
// with the ones measured here on these 7784.)
constexpr std::size_t kRealBSplineEdges = 7784;

struct RealEdge {
  const std::string* file;
  std::size_t edge;  // 1-based, MapShapes order (ModelCurve::edge)
  const BSpline<3>* curve;
  Handle(Geom_BSplineCurve) occt;
  double size;  // the diagonal of the poles' bounding box: the curve lies in it (convex hull)
  std::vector<double> c0_knots;  // interior knots of multiplicity >= degree: possible corners
};

// Every ModelCurve whose source is Geom_BSplineCurve: its size is the diagonal of its poles'
// bounding box, which bounds the curve (convex hull) and needs no length computation.
const std::vector<RealEdge>& real_bspline_edges() {
  static const std::vector<RealEdge> edges = [] {
    std::vector<RealEdge> out;
    for (const auto& f : real_models())
      for (const auto& mc : f.model.curves) {
        if (mc.source != "Geom_BSplineCurve") continue;
        RealEdge e{&f.name, mc.edge, &mc.curve, occt::to_occt(mc.curve), bounding_box(mc.curve.poles()).diagonal(), {}};
        for (const auto& [u, m] : mc.curve.interior_knots())
          if (m >= mc.curve.degree()) e.c0_knots.push_back(u);
        out.push_back(std::move(e));
      }
    return out;
  }();
  return edges;
}

Vec3 vec(const gp_Pnt& p) { return Vec3{{p.X(), p.Y(), p.Z()}}; }

// A polyline of one method on one edge: its parameters and its own points.
struct Polyline {
  std::vector<double> params;
  std::vector<Vec3> points;
  std::string error;  // non-empty: the method threw
};

enum class Method { castel, tangential, quasi_uniform };
const char* method_name(Method m) {
  return m == Method::castel ? "castel" : m == Method::tangential ? "GCPnts_TangentialDeflection" : "GCPnts_QuasiUniformDeflection";
}

// OCCT's two edge tessellations at the chord tolerance `tol`: TangentialDeflection with
// curvature deflection tol and an angular deflection of 1 rad (57 degrees; it never binds
// before the sag does at these tolerances), minimum 2 points and its default UTol 1e-9 and
// MinLen 1e-7; QuasiUniformDeflection with deflection tol and its default continuity C1.
// Both on GeomAdaptor_Curve over castel's domain.
constexpr double kOcctAngularDeflection = 1.0;

template <class G>
Polyline polyline_of(const G& g, bool done = true) {
  Polyline p;
  if (!done) {
    p.error = "not done";
    return p;
  }
  for (int i = 1; i <= g.NbPoints(); ++i) {
    p.params.push_back(g.Parameter(i));
    p.points.push_back(vec(g.Value(i)));
  }
  return p;
}

Polyline occt_polyline(const RealEdge& e, Method m, double tol) {
  const Domain dom = e.curve->domain();
  GeomAdaptor_Curve adaptor(e.occt, dom.first, dom.last);
  try {
    if (m == Method::tangential) return polyline_of(GCPnts_TangentialDeflection(adaptor, kOcctAngularDeflection, tol));
    const GCPnts_QuasiUniformDeflection g(adaptor, tol);
    return polyline_of(g, g.IsDone());
  } catch (const Standard_Failure& f) {
    Polyline p;
    p.error = f.GetMessageString() != nullptr && *f.GetMessageString() != '\0' ? f.GetMessageString() : f.DynamicType()->Name();
    return p;
  }
}

// One method's result on one edge.
struct EdgeResult {
  const RealEdge* edge = nullptr;
  double n_star = 0;
  std::size_t segments = 0;
  double worst = 0;         // the largest true deviation over tol
  bool over = false;        // some segment's true deviation above tol (beyond the slack)
  bool skips_c0 = false;    // some C0 knot is not a vertex (within 1e-9 of the domain)
  bool threw = false;
  std::size_t forced_runs = 0;  // castel: the runs between forced vertices (each needs a chord)
  std::string error;
};

// The measured figures of one method at one relative tolerance over all the edges.
struct Figures {
  std::size_t edges = 0, threw = 0, over = 0, skips_c0 = 0, counted = 0;  // counted: N* >= 4 and no throw
  double median = NAN, p90 = NAN, max_ratio = NAN;  // N/N* over the counted edges
  double total_ratio = NAN;                         // sum N / sum N* over the counted edges
  double worst = 0;                                  // largest true deviation / tol
  std::size_t over_bound = 0;                        // edges with N > 1.5 N* + 2
  std::size_t over_forced_bound = 0;                 // castel: N > 1.5 N* + 2 + (forced runs - 1)
  double median_unforced = NAN, p90_unforced = NAN;  // castel: N/N* over counted edges with no interior forced vertex
  double p90_rounding = NAN;                         // ceil(N*)/N* over the counted edges: what whole chords cost
  std::vector<EdgeResult> results;
};

std::string where(const EdgeResult& r) {
  std::ostringstream s;
  s << *r.edge->file << " edge " << r.edge->edge << " (degree " << r.edge->curve->degree() << ", "
    << r.edge->curve->pole_count() << " poles" << (r.edge->curve->is_rational() ? ", rational" : "")
    << (r.edge->curve->is_periodic() ? ", periodic" : "") << ")";
  return s.str();
}

// Measures a polyline on an edge: its true deviation per segment (OCCT's cached evaluation,
// GeomAdaptor_Curve::D0: an evaluator independent of castel's), and whether every C0 knot is
// a vertex. `check`, per segment, takes the measured deviation and returns the one to count.
EdgeResult measure(const RealEdge& e, const Polyline& p, double tol, double n_star,
                   const std::function<double(std::size_t, double)>& check = {}) {
  EdgeResult r;
  r.edge = &e;
  r.n_star = n_star;
  if (!p.error.empty() || p.params.size() < 2) {
    r.threw = true;
    r.error = p.error.empty() ? "fewer than 2 points" : p.error;
    return r;
  }
  r.segments = p.params.size() - 1;
  GeomAdaptor_Curve adaptor(e.occt);
  const auto curve_at = [&](double t) { return vec(adaptor.Value(t)); };
  for (std::size_t i = 0; i + 1 < p.params.size(); ++i) {
    double dev = true_deviation<3>(curve_at, p.params[i], p.params[i + 1], p.points[i], p.points[i + 1]);
    if (check) dev = check(i, dev);
    r.worst = std::max(r.worst, dev / tol);
    r.over = r.over || dev > tol + measurement_slack(e.size);
  }
  const double near = 1e-9 * e.curve->domain().length();
  for (const double u : e.c0_knots) {
    const auto it = std::lower_bound(p.params.begin(), p.params.end(), u - near);
    if (it == p.params.end() || *it > u + near) r.skips_c0 = true;
  }
  return r;
}

Figures summarise(std::vector<EdgeResult> results) {
  Figures f;
  std::vector<double> ratios, unforced, rounding;
  double sum_n = 0, sum_star = 0;
  for (const auto& r : results) {
    ++f.edges;
    if (r.threw) {
      ++f.threw;
      continue;
    }
    f.over += r.over;
    f.skips_c0 += r.skips_c0;
    f.worst = std::max(f.worst, r.worst);
    const auto n = static_cast<double>(r.segments);
    f.over_bound += n > 1.5 * r.n_star + 2;
    if (r.forced_runs > 0 && n > 1.5 * r.n_star + 2 + static_cast<double>(r.forced_runs - 1)) {
      ++f.over_forced_bound;
      BOOST_TEST_MESSAGE("  over 1.5 N* + 2 + (forced runs - 1): " << *r.edge->file << " edge " << r.edge->edge << ": N "
                                                                   << r.segments << ", N* " << r.n_star);
    }
    if (r.n_star >= 4) {
      ++f.counted;
      ratios.push_back(n / r.n_star);
      if (r.forced_runs == 1) unforced.push_back(n / r.n_star);
      rounding.push_back(std::ceil(r.n_star) / r.n_star);
      sum_n += n, sum_star += r.n_star;
    }
  }
  f.median = quantile(ratios, 0.5);
  f.p90 = quantile(ratios, 0.9);
  f.max_ratio = ratios.empty() ? NAN : *std::max_element(ratios.begin(), ratios.end());
  f.total_ratio = sum_n / sum_star;
  f.median_unforced = quantile(unforced, 0.5);
  f.p90_unforced = quantile(unforced, 0.9);
  f.p90_rounding = quantile(rounding, 0.9);
  f.results = std::move(results);
  return f;
}

std::string describe(const Figures& f) {
  std::ostringstream s;
  s << f.edges << " edges, " << f.threw << " threw, " << f.over << " over tol (worst " << f.worst << " tol), "
    << f.skips_c0 << " skip a C0 knot; over " << f.counted << " with N* >= 4: N/N* median " << f.median << ", p90 "
    << f.p90 << ", max " << f.max_ratio << ", sum N / sum N* " << f.total_ratio << "; N > 1.5 N* + 2 on "
    << f.over_bound;
  return s.str();
}

// The distribution of N/N* (counted edges) and the worst edges by N/N* and by deviation.
void print_details(const char* method, double rel_tol, const Figures& f, std::size_t worst_shown = 5) {
  std::vector<double> ratios;
  for (const auto& r : f.results)
    if (!r.threw && r.n_star >= 4) ratios.push_back(static_cast<double>(r.segments) / r.n_star);
  std::ostringstream s;
  s << method << " at " << rel_tol << " of the edge size: N/N* quantiles";
  for (const double q : {0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 0.95, 0.99, 1.0}) s << " " << q << ":" << quantile(ratios, q);
  BOOST_TEST_MESSAGE(s.str());
  std::vector<const EdgeResult*> by_ratio, by_deviation;
  for (const auto& r : f.results)
    if (!r.threw) by_ratio.push_back(&r), by_deviation.push_back(&r);
  std::sort(by_ratio.begin(), by_ratio.end(), [](const EdgeResult* a, const EdgeResult* b) {
    return static_cast<double>(a->segments) - (1.5 * a->n_star + 2) > static_cast<double>(b->segments) - (1.5 * b->n_star + 2);
  });
  std::sort(by_deviation.begin(), by_deviation.end(), [](const EdgeResult* a, const EdgeResult* b) { return a->worst > b->worst; });
  for (std::size_t i = 0; i < std::min<std::size_t>(worst_shown, by_ratio.size()); ++i)
    BOOST_TEST_MESSAGE("  worst count: " << where(*by_ratio[i]) << ": N " << by_ratio[i]->segments << ", N* "
                                         << by_ratio[i]->n_star << ", C0 knots " << by_ratio[i]->edge->c0_knots.size()
                                         << ", forced runs " << by_ratio[i]->forced_runs);
  for (std::size_t i = 0; i < std::min<std::size_t>(5, by_deviation.size()); ++i)
    BOOST_TEST_MESSAGE("  worst deviation: " << where(*by_deviation[i]) << ": " << by_deviation[i]->worst << " tol, N "
                                             << by_deviation[i]->segments << ", N* " << by_deviation[i]->n_star);
  std::size_t shown = 0;
  for (const auto& r : f.results)
    if (r.threw && shown++ < 3) BOOST_TEST_MESSAGE("  threw: " << where(r) << ": " << r.error);
}

// castel's tessellation of every real B-spline edge at rel_tol of its size, every certificate
// property checked on every segment, the counts against N*.
Figures castel_on_real_edges(double rel_tol, std::size_t& remeasured) {
  std::vector<EdgeResult> results;
  for (const auto& e : real_bspline_edges()) {
    const double tol = rel_tol * e.size;
    const BSpline<3>& c = *e.curve;
    Tessellation<3> t;
    try {
      t = tessellate(c, TessellationOptions(tol));
    } catch (const std::exception& ex) {
      BOOST_ERROR(*e.file << " edge " << e.edge << ": tessellate threw: " << ex.what());
      continue;
    }
    const std::string at = *e.file + " edge " + std::to_string(e.edge);
    const std::size_t n = t.params.size();
    BOOST_TEST_REQUIRE(n >= 2, at);
    BOOST_TEST_REQUIRE(t.points.size() == n, at);
    BOOST_TEST_REQUIRE(t.deviation_bounds.size() == n - 1, at);
    const Domain dom = c.domain();
    BOOST_TEST((same_bits(t.params.front(), dom.first) && same_bits(t.params.back(), dom.last)), at << ": ends");
    bool increasing = true, on_curve = true;
    for (std::size_t i = 0; i < n; ++i) {
      increasing = increasing && (i == 0 || t.params[i] > t.params[i - 1]);
      on_curve = on_curve && vertex_on_curve(c, t, i);
    }
    BOOST_TEST(increasing, at << ": params increasing");
    BOOST_TEST(on_curve, at << ": points on the curve");
    for (const double u : e.c0_knots)
      BOOST_TEST(std::binary_search(t.params.begin(), t.params.end(), u), at << ": C0 knot " << u << " a vertex");
    BOOST_TEST(t.max_deviation == *std::max_element(t.deviation_bounds.begin(), t.deviation_bounds.end()), at);
    BOOST_TEST(t.max_deviation <= tol, at << ": max_deviation " << t.max_deviation << " within tol " << tol);
    std::size_t over_bound = 0, over_tol = 0;
    double worst_excess = 0;
    // OCCT's evaluation of high degrees is off by up to about 1e-11 of the size (5.7e-10 on
    // asmo_car.igs edge 102, degree 15, size 84): a segment it measures above its bound is
    // measured again with castel's correctly rounded evaluation, which decides.
    const auto check = [&](std::size_t i, double dev) {
      const double slack = measurement_slack(e.size);
      if (dev > t.deviation_bounds[i] + slack || dev > tol + slack) {
        ++remeasured;
        dev = true_deviation<3>([&](double u) { return c.evaluate(u); }, t.params[i], t.params[i + 1], t.points[i],
                                t.points[i + 1]);
      }
      over_tol += dev > tol + slack;
      if (dev > t.deviation_bounds[i] + slack) {
        ++over_bound;
        worst_excess = std::max(worst_excess, dev / t.deviation_bounds[i]);
      }
      return dev;
    };
    Polyline p{t.params, t.points, ""};
    EdgeResult r = measure(e, p, tol, optimal_segment_count(c, tol), check);
    BOOST_TEST(over_tol == 0u, at << ": segments whose true deviation exceeds tol: " << over_tol << " (worst " << r.worst << " tol)");
    BOOST_TEST(over_bound == 0u, at << ": segments whose true deviation exceeds their certified bound: " << over_bound
                                    << " (worst " << worst_excess << " times the bound)");
    BOOST_TEST(!r.skips_c0, at);
    r.forced_runs = t.forced.size() - 1;
    results.push_back(std::move(r));
  }
  return summarise(std::move(results));
}

void check_castel(double rel_tol, double median_max, double p90_max) {
  std::size_t remeasured = 0;
  const Figures f = castel_on_real_edges(rel_tol, remeasured);
  BOOST_TEST_MESSAGE("  segments measured again with castel's evaluation: " << remeasured);
  BOOST_TEST_MESSAGE("castel at " << rel_tol << " of the edge size: " << describe(f));
  BOOST_TEST_MESSAGE("  over the " << f.counted << " edges, those without interior forced vertices: N/N* median "
                     << f.median_unforced << ", p90 " << f.p90_unforced << "; N > 1.5 N* + 2 + (forced runs - 1) on "
                     << f.over_forced_bound << "; p90 of ceil(N*)/N* " << f.p90_rounding);
  print_details("castel", rel_tol, f, f.over_bound + 5);
  BOOST_TEST(f.edges == kRealBSplineEdges);
  BOOST_TEST(f.threw == 0u);
  BOOST_TEST(f.over == 0u);
  BOOST_TEST(f.skips_c0 == 0u);
  BOOST_TEST(f.median <= median_max);
  BOOST_TEST(f.p90 <= p90_max);
  // The N <= 1.5 N* + 2 cannot hold where the forced vertices alone need more chords
  // (asmo_car.igs edge 12: 163 C0 knots, N* 15.3 at 1e-3): each run between forced vertices
  // gets the allowance of one, N <= 1.5 N* + 2 + (forced runs - 1). The literal count is
  // printed with the edges (worst count, above).
  // One edge is over even so, b1_euclid.stp edge 185 (degree 12, no interior forced vertex:
  // N 3 at N* 0.62 at 1e-3): it folds back along itself near its start, so a longer chord
  // deviates less than a short one there; two chords hold by the truth, the greedy search
  // (which takes bounds to grow with the chord) finds three.
  BOOST_TEST(f.over_forced_bound <= 1u, "edges with N > 1.5 N* + 2 + (forced runs - 1): " << f.over_forced_bound);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// The real files: castel on the 7784 B-spline edges, N/N* over the edges with N* >= 4 (4136
// at 1e-3, 5206 at 1e-4), N* by optimal_segment_count:
//   1e-3: 0 over tol (worst 0.999998 tol), 0 over their bound, 0 C0 knots skipped, 0 threw;
//         N/N* median 1.0386, p90 1.14994: the 1.15 with no room, and no placement
//         could do much better: on all but 3 edges the count equals that of the greedy
//         placement by the densely sampled true deviation (the fewest chords with the forced
//         vertices kept; measured with a probe, too slow for a test), and the edge above the
//         p90 (asmo_car.igs edge 210, N 8, N* 6.956) needs its 8 by the truth too. Without
//         interior forced vertices the p90 is 1.138, and ceil(N*)/N* alone has p90 1.136 there.
//   1e-4: the same zeros; median 1.0169, p90 1.0709.
// (Measured with greedy steps accepted within 1% of the tolerance, 0.05% where a run's last
// chord is short, and parts halved where the hull terms are loose; with a 3% window and no
// halving: 1.0567 / 1.1602 and 1.0278 / 1.0871.)
BOOST_AUTO_TEST_CASE(castel_on_the_real_edges_at_1e_3, *boost::unit_test::precondition(castel::test::have_real_files())) {
  check_castel(1e-3, 1.06, 1.15);
}

BOOST_AUTO_TEST_CASE(castel_on_the_real_edges_at_1e_4, *boost::unit_test::precondition(castel::test::have_real_files())) {
  check_castel(1e-4, 1.05, 1.10);
}

namespace {

// N* by optimal_segment_count, the figure every count is compared with.
double n_star(const RealEdge& e, double tol) {
  try {
    return optimal_segment_count(*e.curve, tol);
  } catch (const Error&) {
    return NAN;
  }
}

}  // namespace

// OCCT's two edge tessellations on the same edges at the same tolerances, measured the same
// way: printed, and recorded here (they describe OCCT 7.6.3, not castel; nothing is asserted
// on them but that the measurement ran on every edge).
// Measured (OCCT 7.6.3, N* as castel reports it, N/N* over N* >= 4 and no throw):
//   TangentialDeflection 1e-3: 4 threw (Zero Deflection: tol < 1e-7), 31 over tol (0.40%;
//     worst 3.91 tol, napa_hull_patches.igs edges 294 and 297, single chords), 308 skip a C0
//     knot; median 1.0955, p90 1.2047, sum N / sum N* 1.096.
//   TangentialDeflection 1e-4: 30 threw, 31 over tol (0.40%; worst 32.4 tol, b1_euclid.stp
//     edge 984; 28.6 on napa_hull_patches.igs edges 557 and 563), 307 skip a C0 knot; median
//     1.0706, p90 1.1384, sum 1.068.
//   QuasiUniformDeflection 1e-3: 0 threw, 88 over tol (1.13%; worst 202 tol,
//     single_bspline_curve.igs edge 1), 0 skip a C0 knot; median 1.407, p90 1.725, sum 1.385.
//   QuasiUniformDeflection 1e-4: 155 over tol (1.99%; worst 38.4 tol, turbine_euclid.stp
//     edge 71); median 1.439, p90 1.753, sum 1.510.
BOOST_AUTO_TEST_CASE(occt_on_the_real_edges, *boost::unit_test::precondition(castel::test::have_real_files())) {
  for (const double rel_tol : {1e-3, 1e-4})
    for (const Method m : {Method::tangential, Method::quasi_uniform}) {
      std::vector<EdgeResult> results;
      for (const auto& e : real_bspline_edges()) {
        const double tol = rel_tol * e.size;
        results.push_back(measure(e, occt_polyline(e, m, tol), tol, n_star(e, tol)));
      }
      const Figures f = summarise(std::move(results));
      BOOST_TEST_MESSAGE(method_name(m) << " at " << rel_tol << " of the edge size: " << describe(f));
      print_details(method_name(m), rel_tol, f);
      BOOST_TEST(f.edges == kRealBSplineEdges);
    }
}

// ---------------------------------------------------------------------------------------
// Constructed cases, measured with castel's own evaluation (independent of the certificate).

namespace {

template <int D>
struct Checked {
  Tessellation<D> t;
  double n_star = 0;  // optimal_segment_count
  double worst = 0;   // the largest true deviation
  std::size_t segments() const { return t.params.size() - 1; }
};

// Tessellates and checks every property: ends, increasing params, points bit for bit, every
// C0 knot a vertex, every bound within tol, every true deviation within tol and its bound.
template <int D>
Checked<D> checked(const BSpline<D>& c, TessellationOptions options, const std::string& what) {
  Checked<D> r;
  r.t = tessellate(c, options);
  r.n_star = optimal_segment_count(c, options.tolerance);
  const Tessellation<D>& t = r.t;
  const std::size_t n = t.params.size();
  BOOST_TEST_REQUIRE(n >= 2, what);
  BOOST_TEST_REQUIRE(t.points.size() == n, what);
  BOOST_TEST_REQUIRE(t.deviation_bounds.size() == n - 1, what);
  const Domain dom = c.domain();
  BOOST_TEST((same_bits(t.params.front(), dom.first) && same_bits(t.params.back(), dom.last)), what << ": ends");
  const double size = bounding_box(c.poles()).diagonal();
  const double tol = options.tolerance;
  const auto curve_at = [&](double u) { return c.evaluate(u); };
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) BOOST_TEST(t.params[i] > t.params[i - 1], what << ": params[" << i << "]");
    BOOST_TEST(vertex_on_curve(c, t, i), what << ": points[" << i << "]");
  }
  for (const auto& [u, m] : c.interior_knots())
    if (m >= c.degree()) BOOST_TEST(std::binary_search(t.params.begin(), t.params.end(), u), what << ": knot " << u);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double dev = true_deviation<D>(curve_at, t.params[i], t.params[i + 1], t.points[i], t.points[i + 1]);
    r.worst = std::max(r.worst, dev);
    BOOST_TEST(t.deviation_bounds[i] <= tol, what << ": bound " << i);
    BOOST_TEST(dev <= tol + measurement_slack(size), what << ": segment " << i << " deviates " << dev << " > tol " << tol);
    BOOST_TEST(dev <= t.deviation_bounds[i] + measurement_slack(size),
               what << ": segment " << i << " deviates " << dev << " > its bound " << t.deviation_bounds[i]);
  }
  BOOST_TEST_MESSAGE(what << ": N " << n - 1 << ", N* " << r.n_star << ", true deviation " << r.worst
                          << " (tol " << tol << ")");
  return r;
}

template <int D>
Checked<D> checked(const BSpline<D>& c, double tol, const std::string& what) {
  return checked(c, TessellationOptions(tol), what);
}

template <int D>
BSpline<D> bezier_as_bspline(std::vector<Vec<D>> poles, std::vector<double> weights = {}) {
  const std::size_t n = poles.size();
  std::vector<double> knots(2 * n, 0.0);
  std::fill(knots.begin() + static_cast<std::ptrdiff_t>(n), knots.end(), 1.0);
  return BSpline<D>(static_cast<int>(n) - 1, std::move(knots), std::move(poles), std::move(weights));
}

}  // namespace

// peers.md §4 (computed there and checked here): the cubic (0,0),(0,100),(100,100),(100,0):
// N* = 10 sqrt 3 = 17.32 at 0.25 and 10 sqrt 3 sqrt 2.5 = 27.39 at 0.1 (kurbo's flattening
// takes 19 and 30); the quad (0,0),(50,100),(100,0), the parabola y = 2x - x^2/50 whose
// integral of sqrt(curvature) ds is 10 * integral_0^2 (1 + u^2)^(-1/4) du = 16.856772104
// (midpoint rule, 10^6 panels), so N* = 11.920 at 0.25 and 18.846 at 0.1 (kurbo: 13, 20).
BOOST_AUTO_TEST_CASE(reference_numbers_of_peers) {
  const auto cubic = bezier_as_bspline<2>({{{0, 0}}, {{0, 100}}, {{100, 100}}, {{100, 0}}});
  const auto quad = bezier_as_bspline<2>({{{0, 0}}, {{50, 100}}, {{100, 0}}});
  const double quad_integral = 10 * 1.6856772104050697;
  struct Case {
    const BSpline<2>* curve;
    double tol, n_star;
    const char* what;
  };
  const Case cases[] = {{&cubic, 0.25, 10 * std::sqrt(3.0), "cubic at 0.25"},
                        {&cubic, 0.1, 10 * std::sqrt(3.0) * std::sqrt(2.5), "cubic at 0.1"},
                        {&quad, 0.25, quad_integral / std::sqrt(8 * 0.25), "quad at 0.25"},
                        {&quad, 0.1, quad_integral / std::sqrt(8 * 0.1), "quad at 0.1"}};
  for (const auto& k : cases) {
    BOOST_TEST(optimal_segment_count(*k.curve, k.tol) == k.n_star, boost::test_tools::tolerance(1e-4));
    const auto r = checked(*k.curve, k.tol, k.what);
    BOOST_TEST(r.n_star == k.n_star, boost::test_tools::tolerance(1e-4));
    // Close to N*: no more than the p90 allowance (1.10) rounded up, and no fewer
    // than 0.9 N* (the asymptotic count is not a lower bound at a finite tolerance, but
    // far below it no polyline keeps the tolerance).
    BOOST_TEST(static_cast<double>(r.segments()) <= std::ceil(1.10 * k.n_star), k.what);
    BOOST_TEST(static_cast<double>(r.segments()) >= std::floor(0.9 * k.n_star), k.what);
  }
}

// A rational circle: the fewest chords of a circle of radius r within tol are exactly
// ceil(2 pi / (2 acos(1 - tol / r))) (equal sagittas), 45 for r = 100 at 0.25 (peers.md §4),
// and N* = 2 pi sqrt(r / (8 tol)). nurbs_circle's quadrant joints are double knots of a
// quadratic (multiplicity = degree), forced vertices by the API (tessellation.hpp) though the
// circle is smooth there: the fewest chords with them are 4 ceil((pi / 2) / (2 acos(1 - tol / r))).
// A 90-degree arc (one rational piece, no interior knot) has no forced vertex inside.
BOOST_AUTO_TEST_CASE(rational_circle_near_the_exact_minimum) {
  for (const auto& [r, tol] : {std::pair{100.0, 0.25}, std::pair{1.0, 1e-4}, std::pair{3.0, 1e-2}}) {
    const double step = 2 * std::acos(1 - tol / r);  // the largest angle one chord may span
    const double minimum = std::ceil(2 * std::numbers::pi / step);
    const double with_quadrants = 4 * std::ceil(std::numbers::pi / 2 / step);
    const double n_star = 2 * std::numbers::pi * std::sqrt(r / (8 * tol));
    const auto circle = nurbs_circle(Vec2{{5, -7}}, r);
    BOOST_TEST(optimal_segment_count(circle, tol) == n_star, boost::test_tools::tolerance(1e-4));
    const auto c = checked(circle, tol, "circle r " + std::to_string(r) + " at " + std::to_string(tol));
    BOOST_TEST_MESSAGE("  the fewest chords: " << minimum << "; with the 4 quadrant points forced: " << with_quadrants);
    BOOST_TEST(static_cast<double>(c.segments()) >= with_quadrants);
    BOOST_TEST(static_cast<double>(c.segments()) <= with_quadrants + 1);
    const auto arc = nurbs_arc(Vec2{{5, -7}}, r, 0.3, std::numbers::pi / 2);
    const double arc_minimum = std::ceil(std::numbers::pi / 2 / step);
    BOOST_TEST(optimal_segment_count(arc, tol) == n_star / 4, boost::test_tools::tolerance(1e-4));
    const auto a = checked(arc, tol, "90-degree arc r " + std::to_string(r) + " at " + std::to_string(tol));
    BOOST_TEST(static_cast<double>(a.segments()) >= arc_minimum);
    BOOST_TEST(static_cast<double>(a.segments()) <= arc_minimum + 1, "N " << a.segments() << ", minimum " << arc_minimum);
  }
  // The same circle in 3D, tilted: 4 * 12 = 48 with the quadrant points, 45 without.
  const double s = std::sqrt(0.5);
  const auto circle3 = nurbs_circle(Vec3{{1, 2, 3}}, Vec3{{s, 0, s}}, Vec3{{0, 1, 0}}, 100.0);
  const auto c = checked(circle3, 0.25, "tilted 3D circle r 100 at 0.25");
  BOOST_TEST(c.segments() >= 48u);
  BOOST_TEST(c.segments() <= 49u);
}

// A 1e-6 long cubic far from the origin (ulp 1e-13 at x = 1000): at an absolute tolerance of
// 1e-4 at most two chords (its ends are within the tolerance of each other, and castel takes
// such a run as closed: two chords); at 1e-4 of its size (1e-10) close to N*. OCCT's TangentialDeflection
// (MinLen 1e-7) throws on such edges (issue 7): printed.
BOOST_AUTO_TEST_CASE(tiny_edges) {
  const double L = 1e-6;
  const auto tiny = bezier_as_bspline<3>(
      {{{1000, 1, 2}}, {{1000 + L / 3, 1 + L / 2, 2}}, {{1000 + 2 * L / 3, 1 - L / 2, 2}}, {{1000 + L, 1, 2 + L / 4}}});
  const auto coarse = checked(tiny, 1e-4, "tiny edge at 1e-4");
  BOOST_TEST(coarse.segments() <= 2u);
  const double size = bounding_box(tiny.poles()).diagonal();
  const auto fine = checked(tiny, 1e-4 * size, "tiny edge at 1e-4 of its size");
  BOOST_TEST(static_cast<double>(fine.segments()) <= 1.5 * fine.n_star + 2);
  BOOST_TEST(fine.n_star >= 4);
  GeomAdaptor_Curve adaptor(occt::to_occt(tiny));
  try {
    GCPnts_TangentialDeflection g(adaptor, kOcctAngularDeflection, 1e-4 * size);
    BOOST_TEST_MESSAGE("OCCT TangentialDeflection on the tiny edge: " << g.NbPoints() << " points");
  } catch (const Standard_Failure& f) {
    BOOST_TEST_MESSAGE("OCCT TangentialDeflection on the tiny edge throws: " << f.DynamicType()->Name());
  }
}

// Closed curves: periodic (one period, closed) and clamped with equal end poles.
BOOST_AUTO_TEST_CASE(closed_curves) {
  // Periodic cubic on a hexagon: 6 distinct poles, the first 3 repeated, uniform knots.
  std::vector<Vec2> hexagon;
  for (int i = 0; i < 9; ++i) {
    const double a = 2 * std::numbers::pi * (i % 6) / 6;
    hexagon.push_back(Vec2{{(i % 2 == 0 ? 10.0 : 6.0) * std::cos(a), (i % 2 == 0 ? 10.0 : 6.0) * std::sin(a)}});
  }
  std::vector<double> knots;
  for (int i = 0; i < 13; ++i) knots.push_back(i);
  const BSpline<2> periodic(3, knots, hexagon, {}, true);
  for (const double tol : {1e-2, 1e-4}) {
    const auto c = checked(periodic, tol, "periodic cubic at " + std::to_string(tol));
    BOOST_TEST(distance(c.t.points.front(), c.t.points.back()) <= 1e-12);
    BOOST_TEST(static_cast<double>(c.segments()) <= 1.5 * c.n_star + 2);
  }
  // Clamped closed: a teardrop whose ends meet at a corner.
  const BSpline<2> teardrop(3, {0, 0, 0, 0, 1, 2, 3, 3, 3, 3},
                            {{{0, 0}}, {{2, 1}}, {{3, 3}}, {{1, 4}}, {{-1, 3}}, {{0, 0}}});
  for (const double tol : {1e-2, 1e-4}) {
    const auto c = checked(teardrop, tol, "clamped closed teardrop at " + std::to_string(tol));
    BOOST_TEST(same_bits(c.t.points.front(), c.t.points.back()));
    BOOST_TEST(static_cast<double>(c.segments()) <= 1.5 * c.n_star + 2);
  }
}

// A curve that folds back within one chord: collinear poles (0,0),(3,0),(-2,0),(1,0), which
// runs to (1,0), back to (0,0) and on to (1,0) (cusps at t = 1/4 and 3/4, forced vertices);
// every sag test against a chord's line sees 0. Then the same lifted off the line by 1e-3
// (no cusp: two tight turns), and a hairpin that overruns its own chord.
BOOST_AUTO_TEST_CASE(curve_folding_back_within_one_chord) {
  const auto fold = bezier_as_bspline<2>({{{0, 0}}, {{3, 0}}, {{-2, 0}}, {{1, 0}}});
  for (const double tol : {1e-2, 1e-4}) {
    const auto c = checked(fold, tol, "collinear fold at " + std::to_string(tol));
    BOOST_TEST(c.segments() >= 2u);  // one chord deviates by about 0.5
  }
  const auto lifted = bezier_as_bspline<3>({{{0, 0, 0}}, {{3, 1e-3, 0}}, {{-2, -1e-3, 1e-3}}, {{1, 0, 0}}});
  const auto l = checked(lifted, 1e-4, "lifted fold at 1e-4");
  BOOST_TEST(static_cast<double>(l.segments()) <= 1.5 * l.n_star + 2);
  // A hairpin: out to x = 1.5 and back to (0.5, 0), past its own chord from (0, 0).
  const auto hairpin = bezier_as_bspline<2>({{{0, 0}}, {{2, 0.2}}, {{2, -0.2}}, {{0.5, 0}}});
  for (const double tol : {1e-2, 1e-4}) {
    const auto h = checked(hairpin, tol, "hairpin at " + std::to_string(tol));
    BOOST_TEST(h.segments() >= 2u);
    BOOST_TEST(static_cast<double>(h.segments()) <= 1.5 * h.n_star + 2);
  }
}

// The measurement itself, on chords whose deviation is known in closed form: a 90-degree arc
// of radius 1 against its chord (the sagitta 1 - cos(pi / 4)), and the collinear fold
// x(t) = 9t - 24t^2 + 16t^3 (x' = 0 at t = 1/4, x = 1, and t = 3/4, x = 0: it runs to the
// chord's end, back to its start and on to its end) against its chord (deviation 0) and
// against the chord (0,0)-(0.5,0) (deviation 0.5, at x = 1).
BOOST_AUTO_TEST_CASE(true_deviation_measures_known_chords) {
  const auto arc = nurbs_arc(Vec2{{0, 0}}, 1.0, 0.0, std::numbers::pi / 2);
  const Domain d = arc.domain();
  const auto arc_at = [&](double t) { return arc.evaluate(t); };
  const double sag = true_deviation<2>(arc_at, d.first, d.last, arc.evaluate(d.first), arc.evaluate(d.last));
  BOOST_TEST(sag == 1 - std::cos(std::numbers::pi / 4), boost::test_tools::tolerance(1e-12));
  const auto fold = bezier_as_bspline<2>({{{0, 0}}, {{3, 0}}, {{-2, 0}}, {{1, 0}}});
  const auto fold_at = [&](double t) { return fold.evaluate(t); };
  BOOST_TEST(true_deviation<2>(fold_at, 0.0, 1.0, Vec2{{0, 0}}, Vec2{{0.5, 0}}) == 0.5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(true_deviation<2>(fold_at, 0.0, 1.0, Vec2{{0, 0}}, Vec2{{1, 0}}) <= 1e-15);
}

// A nearly straight S (an inflection in the middle): one chord at a tolerance above its sag
// (the curve stays within 2e-5 of its chord), then refined at a tolerance below.
BOOST_AUTO_TEST_CASE(nearly_straight_s_shaped_edge) {
  const auto s = bezier_as_bspline<2>({{{0, 0}}, {{1, 1e-4}}, {{2, -1e-4}}, {{3, 0}}});
  BOOST_TEST(checked(s, 1e-3, "S at 1e-3").segments() == 1u);
  const auto fine = checked(s, 1e-7, "S at 1e-7");
  BOOST_TEST(fine.segments() >= 2u);
  BOOST_TEST(static_cast<double>(fine.segments()) <= 1.5 * fine.n_star + 2);
}

// The cubic (0,0),(1,1),(0,1),(1,0) has C'(1/2) = 0, a cusp: a forced vertex at 1/2.
BOOST_AUTO_TEST_CASE(interior_cusp_is_a_vertex) {
  const auto cusp = bezier_as_bspline<2>({{{0, 0}}, {{1, 1}}, {{0, 1}}, {{1, 0}}});
  for (const double tol : {1e-2, 1e-5}) {
    const auto c = checked(cusp, tol, "cusp at " + std::to_string(tol));
    bool found = false;
    for (const std::size_t i : c.t.forced) found = found || std::fabs(c.t.params[i] - 0.5) <= 1e-9;
    BOOST_TEST(found, "a forced vertex at the cusp, 0.5");
    BOOST_TEST(c.t.forced.front() == 0u);
    BOOST_TEST(c.t.forced.back() == c.t.params.size() - 1);
  }
}

// Degree 25 (OCCT's highest), random poles (fixed seed), polynomial and rational.
BOOST_AUTO_TEST_CASE(degree_25) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> weight(0.5, 2.0);
  std::vector<Vec3> poles(26);
  std::vector<double> weights(26);
  for (std::size_t i = 0; i < poles.size(); ++i) {
    poles[i] = Vec3{{static_cast<double>(i) + unit(rng), 3 * unit(rng), unit(rng)}};
    weights[i] = weight(rng);
  }
  for (const bool rational : {false, true}) {
    const auto c = bezier_as_bspline<3>(poles, rational ? weights : std::vector<double>{});
    for (const double rel : {1e-3, 1e-4}) {
      const double tol = rel * bounding_box(c.poles()).diagonal();
      const auto r = checked(c, tol, std::string(rational ? "rational " : "") + "degree 25 at " + std::to_string(rel));
      BOOST_TEST(static_cast<double>(r.segments()) <= 1.5 * r.n_star + 2);
    }
  }
}

// Bad input: a tolerance not finite and > 0, or one that needs more than max_points.
BOOST_AUTO_TEST_CASE(bad_input) {
  const auto circle = nurbs_circle(Vec2{{0, 0}}, 1.0);
  for (const double tol : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const std::string msg = castel::test::error_message([&] { tessellate(circle, TessellationOptions(tol)); });
    BOOST_TEST(msg.find("tolerance") != std::string::npos, tol << ": " << msg);
    BOOST_TEST(msg != "no castel::Error");
  }
  // r = 1 at 1e-10 needs about 2 pi sqrt(1 / 8e-10) = 222144 chords; with the quadrant points
  // forced, 4 ceil((pi / 2) / (2 acos(1 - 1e-10))) = 222148.
  TessellationOptions o = TessellationOptions(1e-10);
  o.max_points = 1000;
  const std::string msg = castel::test::error_message([&] { tessellate(circle, o); });
  BOOST_TEST(msg.find("max_points") != std::string::npos, msg);
  bool says_how_many = false;
  const std::regex integer("[0-9]+");
  for (auto it = std::sregex_iterator(msg.begin(), msg.end(), integer); it != std::sregex_iterator(); ++it)
    says_how_many = says_how_many || std::stod(it->str()) > 1000;
  BOOST_TEST(says_how_many, msg);
  // With room for it, the same tolerance works.
  o.max_points = 1'000'000;
  const auto t = tessellate(circle, o);
  BOOST_TEST(t.params.size() - 1 >= 222148u);
  BOOST_TEST(t.params.size() - 1 <= 224370u);  // within 1% of the fewest (222531 measured)
  TessellationOptions bad = TessellationOptions(1e-3);
  bad.min_points = 10, bad.max_points = 5;
  BOOST_TEST(castel::test::error_message([&] { tessellate(circle, bad); }) != "no castel::Error");
  TessellationOptions bad_length = TessellationOptions(1e-3);
  bad_length.max_length = 0.0;
  BOOST_TEST(castel::test::error_message([&] { tessellate(circle, bad_length); }).find("max_length") != std::string::npos);
  TessellationOptions bad_angle = TessellationOptions(1e-3);
  bad_angle.max_angle_deg = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(castel::test::error_message([&] { tessellate(circle, bad_angle); }).find("max_angle") != std::string::npos);
}
