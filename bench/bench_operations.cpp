// Operations on whole curves against OCCT, each on identical input, the results checked
// against each other before anything is timed (a disagreement aborts with a message):
//   continuity/C/castel        knot_continuity of every curve (what the CLI's analyze runs);
//   continuity/C/occt          LocalAnalysis_CurveContinuity at the same knots with Order C2,
//                              G1 and, where G1 holds, G2 (it computes only the order asked),
//                              on the knot's two adjacent spans split off beforehand (at a knot
//                              Geom_BSplineCurve::D2 is right-sided: occt-cgal.md §1.8);
//   continuity/C/occt_split    the same with the splitting (GeomConvert::SplitBSplineCurve)
//                              timed too, which is what a user starting from the curve pays;
//   interpolation/N/castel     interpolate, cubic, N points, uniform parameters, both end
//                              tangents given; /occt: GeomAPI_Interpolate with the same
//                              points, parameters and tangents (Load(.., Scale = false));
//   decomposition/C/castel     decompose_to_bezier; /occt: GeomConvert_BSplineCurveToBezierCurve
//                              and its Arcs.
// Each castel row carries x_occt: the OCCT row's time over castel's, from the same run.
#include <benchmark/benchmark.h>

#include <GeomAPI_Interpolate.hxx>
#include <GeomConvert.hxx>
#include <GeomConvert_BSplineCurveToBezierCurve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <LocalAnalysis_CurveContinuity.hxx>
#include <Standard_Failure.hxx>
#include <TColGeom_Array1OfBezierCurve.hxx>
#include <TColStd_HArray1OfReal.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "castel/bspline.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/curve_continuity.hpp"
#include "castel/interpolation.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "run_reporter.hpp"

namespace {

using castel::BSpline;
using castel::Vec3;

[[noreturn]] void disagree(const std::string& what) {
  std::fprintf(stderr, "bench_operations: %s\n", what.c_str());
  std::exit(1);
}

std::vector<Vec3> random_poles(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> coord(-100, 100);
  std::vector<Vec3> poles(static_cast<std::size_t>(count));
  for (auto& p : poles) p = {{coord(rng), coord(rng), coord(rng)}};
  return poles;
}

// Clamped, interior knots 1, 2, ... each of multiplicity drawn from `multiplicities`: with
// random poles a knot of multiplicity m is C^(p-m) and no more, G as C, far from any
// tolerance (no cusp, no straight piece), so both analyses have clear answers.
BSpline<3> random_bspline(std::mt19937& rng, int degree, int count, const std::vector<int>& multiplicities,
                          bool rational) {
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, 0.0);
  std::uniform_int_distribution<std::size_t> pick(0, multiplicities.size() - 1);
  const auto interior = static_cast<std::size_t>(count - degree - 1);
  double value = 0;
  while (knots.size() < interior + static_cast<std::size_t>(degree) + 1) {
    value += 1;
    const int m = std::min(multiplicities[pick(rng)], static_cast<int>(interior + static_cast<std::size_t>(degree) + 1 - knots.size()));
    knots.insert(knots.end(), static_cast<std::size_t>(m), value);
  }
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, value + 1);
  std::vector<double> w;
  if (rational) {
    std::uniform_real_distribution<double> weight(0.5, 2);
    for (int i = 0; i < count; ++i) w.push_back(weight(rng));
  }
  return BSpline<3>(degree, knots, random_poles(rng, count), w);
}

// ---- continuity

struct OcctJoint {
  Handle(Geom_BSplineCurve) in, out;  // the spans before and after the knot
};

struct ContinuityCase {
  std::string name;
  std::vector<BSpline<3>> curves;
  std::vector<Handle(Geom_BSplineCurve)> geoms;
  std::vector<OcctJoint> joints;  // every curve's interior knots, in order
};

OcctJoint split_at(const Handle(Geom_BSplineCurve)& g, int knot) {
  return {GeomConvert::SplitBSplineCurve(g, knot - 1, knot), GeomConvert::SplitBSplineCurve(g, knot, knot + 1)};
}

// The highest C and G orders (up to 2) LocalAnalysis grants; -1 when even C0 / G0 fails or
// the analysis is not done (a null derivative: not met here). G2 is asked only where G1
// holds, and even there it throws LProp_NotDefined when a side's curvature is below EpsNul
// (0.001 per model unit, LProp_CLProps::Normal): G2 is then undefined for OCCT.
struct OcctOrders {
  int C = -1, G = -1;
  bool g2_defined = true;
};

OcctOrders local_analysis(const OcctJoint& j) {
  const double u1 = j.in->LastParameter(), u2 = j.out->FirstParameter();
  OcctOrders o;
  LocalAnalysis_CurveContinuity c(j.in, u1, j.out, u2, GeomAbs_C2);
  if (c.IsDone()) o.C = c.IsC2() ? 2 : c.IsC1() ? 1 : c.IsC0() ? 0 : -1;
  LocalAnalysis_CurveContinuity g1(j.in, u1, j.out, u2, GeomAbs_G1);
  if (g1.IsDone()) o.G = g1.IsG1() ? 1 : g1.IsC0() ? 0 : -1;
  if (o.G == 1) {
    try {
      LocalAnalysis_CurveContinuity g2(j.in, u1, j.out, u2, GeomAbs_G2);
      if (g2.IsDone() && g2.IsG2()) o.G = 2;
    } catch (const Standard_Failure&) {
      o.g2_defined = false;  // a curvature below EpsNul: LProp's Normal throws
    }
  }
  return o;
}

ContinuityCase make_continuity(std::string name, unsigned seed, int degree, const std::vector<int>& multiplicities,
                               bool rational) {
  ContinuityCase c{std::move(name), {}, {}, {}};
  std::mt19937 rng(seed);
  for (int i = 0; i < 16; ++i) {
    c.curves.push_back(random_bspline(rng, degree, 64, multiplicities, rational));
    c.geoms.push_back(castel::occt::to_occt(c.curves.back()));
    for (int k = 2; k < c.geoms.back()->NbKnots(); ++k) c.joints.push_back(split_at(c.geoms.back(), k));
  }
  // The check: castel's orders capped at 2 (at 1 where OCCT's G2 is undefined) equal
  // LocalAnalysis's, joint by joint (OCCT's C1 looks at directions only and its C2 at a
  // linear reparametrisation: on these curves, whose orders are clear-cut, no difference).
  std::size_t j = 0;
  int counts[3] = {0, 0, 0}, undefined = 0;
  for (const auto& curve : c.curves)
    for (const auto& k : castel::knot_continuity(curve)) {
      const OcctOrders o = local_analysis(c.joints.at(j++));
      const int C = std::min(k.joint.C, 2), G = std::min(k.joint.G, o.g2_defined ? 2 : 1);
      undefined += !o.g2_defined;
      if (C != o.C || G != o.G)
        disagree("continuity/" + c.name + ": at the knot t = " + std::to_string(k.t) + " (multiplicity " +
                 std::to_string(k.multiplicity) + ") castel says C" + std::to_string(k.joint.C) + " G" +
                 std::to_string(k.joint.G) + ", LocalAnalysis C" + std::to_string(o.C) + " G" + std::to_string(o.G));
      ++counts[std::max(G, 0)];
    }
  if (j != c.joints.size()) disagree("continuity/" + c.name + ": castel and OCCT see different numbers of knots");
  std::fprintf(stderr, "continuity/%s: %zu knots agree (G0 %d, G1 %d, G2 %d; G2 undefined for OCCT at %d)\n",
               c.name.c_str(), j, counts[0], counts[1], counts[2], undefined);
  return c;
}

// ---- interpolation

struct InterpolationCase {
  std::string name;
  std::vector<Vec3> points;
  std::vector<double> params;
  Vec3 start_tangent, end_tangent;
  Handle(TColgp_HArray1OfPnt) occt_points;
  Handle(TColStd_HArray1OfReal) occt_params;
};

// Points on a helix with a little noise, parameters 0, 1, ..., n - 1: uniform, so that the
// averaging knots of castel (The NURBS Book eq. 9.22) are the parameters, GeomAPI_Interpolate's
// knots: both solve for the same cubic, the one interpolant in that space.
InterpolationCase make_interpolation(int n, unsigned seed) {
  InterpolationCase c;
  c.name = std::to_string(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(-0.5, 0.5);
  c.occt_points = new TColgp_HArray1OfPnt(1, n);
  c.occt_params = new TColStd_HArray1OfReal(1, n);
  for (int i = 0; i < n; ++i) {
    const double a = 0.3 * i;
    c.points.push_back({{50 * std::cos(a) + noise(rng), 50 * std::sin(a) + noise(rng), 0.5 * i + noise(rng)}});
    c.params.push_back(i);
    c.occt_points->SetValue(i + 1, gp_Pnt(c.points.back()[0], c.points.back()[1], c.points.back()[2]));
    c.occt_params->SetValue(i + 1, i);
  }
  c.start_tangent = {{0, 15, 0.5}};
  c.end_tangent = {{-15 * std::sin(0.3 * (n - 1)), 15 * std::cos(0.3 * (n - 1)), 0.5}};
  return c;
}

BSpline<3> castel_interpolate(const InterpolationCase& c) {
  castel::InterpolationOptions<3> o;
  o.degree = 3;
  o.params = c.params;
  o.start_tangent = c.start_tangent;
  o.end_tangent = c.end_tangent;
  return castel::interpolate(c.points, o).curve;
}

Handle(Geom_BSplineCurve) occt_interpolate(const InterpolationCase& c) {
  GeomAPI_Interpolate in(c.occt_points, c.occt_params, Standard_False, 1e-9);
  in.Load(gp_Vec(c.start_tangent[0], c.start_tangent[1], c.start_tangent[2]),
          gp_Vec(c.end_tangent[0], c.end_tangent[1], c.end_tangent[2]), Standard_False);
  in.Perform();
  if (!in.IsDone()) disagree("interpolation/" + c.name + ": GeomAPI_Interpolate failed");
  return in.Curve();
}

// The two curves at 2000 parameters across the domain agree to 1e-9 of the points' size
// (both solve a well-conditioned banded system in double: some 1e-13 expected).
void check_interpolation(const InterpolationCase& c) {
  const BSpline<3> mine = castel_interpolate(c);
  const Handle(Geom_BSplineCurve) theirs = occt_interpolate(c);
  double scale = 0;
  for (const auto& q : c.points) scale = std::max(scale, castel::max_abs(q));
  const double first = c.params.front(), last = c.params.back();
  for (int i = 0; i <= 2000; ++i) {
    const double t = first + (last - first) * i / 2000.0;
    const gp_Pnt p = theirs->Value(t);
    const double d = castel::max_abs(mine.evaluate(t) - Vec3{{p.X(), p.Y(), p.Z()}});
    if (!(d <= 1e-9 * scale))
      disagree("interpolation/" + c.name + ": the curves differ by " + std::to_string(d) + " at t = " + std::to_string(t));
  }
  std::fprintf(stderr, "interpolation/%s: the two curves agree at 2001 parameters\n", c.name.c_str());
}

// ---- Bézier decomposition

struct DecompositionCase {
  std::string name;
  BSpline<3> curve;
  Handle(Geom_BSplineCurve) geom;
};

std::vector<Handle(Geom_BezierCurve)> occt_decompose(const Handle(Geom_BSplineCurve)& g) {
  GeomConvert_BSplineCurveToBezierCurve convert(g);
  TColGeom_Array1OfBezierCurve arcs(1, convert.NbArcs());
  convert.Arcs(arcs);
  return {arcs.begin(), arcs.end()};
}

// The same pieces: their number, and each one's poles and weights to 1e-12 of the largest
// |coordinate| (knot insertion in double on both sides).
void check_decomposition(const DecompositionCase& c) {
  const auto mine = castel::decompose_to_bezier(c.curve);
  const auto theirs = occt_decompose(c.geom);
  if (mine.size() != theirs.size())
    disagree("decomposition/" + c.name + ": castel gives " + std::to_string(mine.size()) + " pieces, OCCT " +
             std::to_string(theirs.size()));
  double scale = 0;
  for (const auto& p : c.curve.poles()) scale = std::max(scale, castel::max_abs(p));
  for (std::size_t i = 0; i < mine.size(); ++i) {
    const auto& b = mine[i].curve;
    if (b.degree() != theirs[i]->Degree()) disagree("decomposition/" + c.name + ": degrees differ");
    for (int j = 0; j <= b.degree(); ++j) {
      const gp_Pnt p = theirs[i]->Pole(j + 1);
      const double d = castel::max_abs(b.poles()[static_cast<std::size_t>(j)] - Vec3{{p.X(), p.Y(), p.Z()}});
      const double dw = std::abs(b.weight(j) - theirs[i]->Weight(j + 1));
      if (!(d <= 1e-12 * scale) || !(dw <= 1e-12))
        disagree("decomposition/" + c.name + ": piece " + std::to_string(i) + ", pole " + std::to_string(j) +
                 " differs by " + std::to_string(d) + " (weight by " + std::to_string(dw) + ")");
    }
  }
  std::fprintf(stderr, "decomposition/%s: %zu pieces agree\n", c.name.c_str(), mine.size());
}

class RatioReporter : public castel::bench::RunReporter {
 protected:
  void on_run(Run& r, const std::string& name, double s) override {
    const auto slash = name.rfind('/');
    if (name.substr(slash + 1) != "castel" || !(s > 0)) return;
    const std::string prefix = name.substr(0, slash);
    if (const auto o = seconds_.find(prefix + "/occt"); o != seconds_.end()) r.counters["x_occt"] = o->second / s;
    if (const auto o = seconds_.find(prefix + "/occt_split"); o != seconds_.end()) r.counters["x_occt_split"] = o->second / s;
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // The OCCT rows run first in each case, so that the castel row finds their time.
  static const std::vector<ContinuityCase> continuity{
      make_continuity("cubic", 21, 3, {1, 1, 2, 3}, false),
      make_continuity("quintic", 22, 5, {1, 2, 3, 4, 5}, false),
      make_continuity("rational_cubic", 23, 3, {1, 1, 2, 3}, true),
  };
  for (const auto& c : continuity) {
    const auto items = static_cast<std::int64_t>(c.joints.size());
    benchmark::RegisterBenchmark(("continuity/" + c.name + "/occt").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state)
        for (const auto& j : c.joints) benchmark::DoNotOptimize(local_analysis(j));
      state.SetItemsProcessed(state.iterations() * items);
    });
    benchmark::RegisterBenchmark(("continuity/" + c.name + "/occt_split").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state)
        for (const auto& g : c.geoms)
          for (int k = 2; k < g->NbKnots(); ++k) benchmark::DoNotOptimize(local_analysis(split_at(g, k)));
      state.SetItemsProcessed(state.iterations() * items);
    });
    benchmark::RegisterBenchmark(("continuity/" + c.name + "/castel").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state)
        for (const auto& curve : c.curves) benchmark::DoNotOptimize(castel::knot_continuity(curve));
      state.SetItemsProcessed(state.iterations() * items);
    });
  }
  static const std::vector<InterpolationCase> interpolation{make_interpolation(32, 31), make_interpolation(1024, 32)};
  for (const auto& c : interpolation) {
    check_interpolation(c);
    const auto items = static_cast<std::int64_t>(c.points.size());
    benchmark::RegisterBenchmark(("interpolation/" + c.name + "/occt").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state) benchmark::DoNotOptimize(occt_interpolate(c));
      state.SetItemsProcessed(state.iterations() * items);
    });
    benchmark::RegisterBenchmark(("interpolation/" + c.name + "/castel").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state) benchmark::DoNotOptimize(castel_interpolate(c));
      state.SetItemsProcessed(state.iterations() * items);
    });
  }
  static std::vector<DecompositionCase> decomposition;
  {
    std::mt19937 rng(41);
    for (const auto& [name, degree, rational] :
         std::vector<std::tuple<std::string, int, bool>>{{"cubic", 3, false}, {"degree7", 7, false}, {"rational_cubic", 3, true}}) {
      BSpline<3> curve = random_bspline(rng, degree, 64, {1}, rational);
      Handle(Geom_BSplineCurve) geom = castel::occt::to_occt(curve);
      decomposition.push_back({name, std::move(curve), geom});
    }
  }
  for (const auto& c : decomposition) {
    check_decomposition(c);
    const auto items = static_cast<std::int64_t>(c.geom->NbKnots() - 1);
    benchmark::RegisterBenchmark(("decomposition/" + c.name + "/occt").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state) benchmark::DoNotOptimize(occt_decompose(c.geom));
      state.SetItemsProcessed(state.iterations() * items);
    });
    benchmark::RegisterBenchmark(("decomposition/" + c.name + "/castel").c_str(), [&c, items](benchmark::State& state) {
      for (auto _ : state) benchmark::DoNotOptimize(castel::decompose_to_bezier(c.curve));
      state.SetItemsProcessed(state.iterations() * items);
    });
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
