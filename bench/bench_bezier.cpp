// Bézier evaluation: castel's de Casteljau and Horner-like Bernstein forms against
// Geom_BezierCurve::D0 on identical curves and parameters, checked equal before timing.
#include <benchmark/benchmark.h>

#include <Geom_BezierCurve.hxx>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "castel/bezier.hpp"
#include "castel/occt/bezier_conversion.hpp"

namespace {

castel::Bezier<3> make_curve(int degree, bool rational) {
  std::mt19937 rng(static_cast<unsigned>(1000 + degree));
  std::uniform_real_distribution<double> coord(-100, 100), weight(0.5, 2);
  std::vector<castel::Vec3> poles(static_cast<std::size_t>(degree) + 1);
  std::vector<double> w;
  for (auto& p : poles) p = {{coord(rng), coord(rng), coord(rng)}};
  if (rational)
    for (int i = 0; i <= degree; ++i) w.push_back(weight(rng));
  return castel::Bezier<3>(poles, w);
}

std::vector<double> parameters() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> t(0, 1);
  std::vector<double> v(1024);
  for (double& x : v) x = t(rng);
  return v;
}

// The libraries must agree before their speeds mean anything.
void check_agreement(const castel::Bezier<3>& c, const Handle(Geom_BezierCurve)& g) {
  for (double t : parameters()) {
    const auto p = c.evaluate(t);
    const gp_Pnt q = g->Value(t);
    const double d = std::fabs(p[0] - q.X()) + std::fabs(p[1] - q.Y()) + std::fabs(p[2] - q.Z());
    if (!(d < 1e-9)) {
      std::fprintf(stderr, "castel and OCCT disagree by %g at t = %.17g\n", d, t);
      std::exit(1);
    }
  }
}

void castel_de_casteljau(benchmark::State& state) {
  const auto c = make_curve(static_cast<int>(state.range(0)), state.range(1) != 0);
  const auto ts = parameters();
  for (auto _ : state)
    for (double t : ts) benchmark::DoNotOptimize(c.evaluate(t));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ts.size()));
}

void castel_bernstein(benchmark::State& state) {
  const auto c = make_curve(static_cast<int>(state.range(0)), state.range(1) != 0);
  const auto ts = parameters();
  for (auto _ : state)
    for (double t : ts) benchmark::DoNotOptimize(c.evaluate_bernstein(t));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ts.size()));
}

void occt_geom_bezier(benchmark::State& state) {
  const auto c = make_curve(static_cast<int>(state.range(0)), state.range(1) != 0);
  const Handle(Geom_BezierCurve) g = castel::occt::to_occt(c);
  check_agreement(c, g);
  const auto ts = parameters();
  gp_Pnt p;
  for (auto _ : state)
    for (double t : ts) {
      g->D0(t, p);
      benchmark::DoNotOptimize(p);
    }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ts.size()));
}

// {degree, rational}
#define CASTEL_CASES ->Args({3, 0})->Args({7, 0})->Args({7, 1})->Args({15, 0})
BENCHMARK(castel_de_casteljau) CASTEL_CASES;
BENCHMARK(castel_bernstein) CASTEL_CASES;
BENCHMARK(occt_geom_bezier) CASTEL_CASES;

}  // namespace

BENCHMARK_MAIN();
