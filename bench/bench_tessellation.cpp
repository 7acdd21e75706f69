// Tessellation against OCCT on the real files (issue 7, "castel 6/10": at least 2x faster than
// GCPnts_TangentialDeflection at the same tolerance, certificate included). Over every
// B-spline edge of the real files (ModelCurve source Geom_BSplineCurve), at a chord tolerance
// of 1e-3 and 1e-4 of each edge's size (the diagonal of its poles' bounding box), one
// iteration tessellates every edge:
//   castel/R             castel::tessellate (placement and certified bounds);
//   occt_tangential/R    GCPnts_TangentialDeflection(GeomAdaptor_Curve, 1 rad, tol): the
//                        angular deflection does not bind, the sag tolerance does;
//   occt_quasi_uniform/R GCPnts_QuasiUniformDeflection(GeomAdaptor_Curve, tol, C1).
// Counters: us_per_edge (CPU), points (total over the edges), failed (edges that threw); the
// castel rows carry x_tangential = TangentialDeflection's time / castel's, x_quasi_uniform
// likewise. A summary table follows the runs. Files: $CASTEL_REAL_DATA, else
// ../shared/data/real beside the repository.
#include <benchmark/benchmark.h>

#include <GCPnts_QuasiUniformDeflection.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Standard_Failure.hxx>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "castel/bounding_box.hpp"
#include "castel/error.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/model.hpp"
#include "real_files.hpp"
#include "run_reporter.hpp"
#include "castel/tessellation.hpp"

namespace {

namespace fs = std::filesystem;

using castel::bench::real_data_dir;
using castel::bench::real_files;

struct Edge {
  castel::BSpline<3> curve;
  Handle(Geom_BSplineCurve) occt;
  double size;  // the diagonal of the poles' bounding box
};

// Every B-spline edge of every real file, read once.
const std::vector<Edge>& edges() {
  static const std::vector<Edge> all = [] {
    const std::vector<fs::path> files = real_files();
    std::vector<Edge> out;
    for (const auto& f : files)
      for (auto& mc : castel::occt::read_model(f.string()).curves)
        if (mc.source == "Geom_BSplineCurve") {
          const double size = castel::bounding_box(mc.curve.poles()).diagonal();
          auto occt = castel::occt::to_occt(mc.curve);
          out.push_back({std::move(mc.curve), std::move(occt), size});
        }
    return out;
  }();
  return all;
}

enum class Method { castel, tangential, quasi_uniform };

// The points of one edge's polyline, or 0 where the method threw.
std::size_t tessellate_edge(const Edge& e, Method m, double rel_tol) {
  const double tol = rel_tol * e.size;
  try {
    if (m == Method::castel) {
      castel::TessellationOptions o;
      o.tolerance = tol;
      return castel::tessellate(e.curve, o).points.size();
    }
    const castel::Domain dom = e.curve.domain();
    const GeomAdaptor_Curve adaptor(e.occt, dom.first, dom.last);
    if (m == Method::tangential) {
      const GCPnts_TangentialDeflection g(adaptor, 1.0, tol);
      return static_cast<std::size_t>(g.NbPoints());
    }
    const GCPnts_QuasiUniformDeflection g(adaptor, tol);
    return g.IsDone() ? static_cast<std::size_t>(g.NbPoints()) : 0;
  } catch (const castel::Error&) {
    return 0;
  } catch (const Standard_Failure&) {
    return 0;
  }
}

void bench_tessellation(benchmark::State& state, Method m, double rel_tol) {
  const auto& all = edges();
  std::size_t points = 0, failed = 0;
  for (auto _ : state) {
    points = 0, failed = 0;
    for (const auto& e : all) {
      const std::size_t n = tessellate_edge(e, m, rel_tol);
      points += n;
      failed += n == 0;
    }
    benchmark::DoNotOptimize(points);
  }
  state.counters["edges"] = static_cast<double>(all.size());
  state.counters["points"] = static_cast<double>(points);
  state.counters["failed"] = static_cast<double>(failed);
}

// CPU seconds per iteration and total points of every run so far, by its name ("castel/1e-3").
struct Measured {
  double seconds = 0, points = 0, failed = 0;
};
std::map<std::string, Measured> measured;

// The console output with the per-edge times and the castel rows' ratios, and the summary.
class RatioReporter : public castel::bench::RunReporter {
 protected:
  void on_run(Run& r, const std::string& name, double s) override {
    measured[name] = {s, r.counters["points"].value, r.counters["failed"].value};
    r.counters["us_per_edge"] = 1e6 * s / std::max(1.0, static_cast<double>(r.counters["edges"].value));
    const auto slash = name.find('/');
    if (name.substr(0, slash) != "castel" || !(s > 0)) return;
    const std::string tol = name.substr(slash + 1);
    if (const auto t = measured.find("occt_tangential/" + tol); t != measured.end())
      r.counters["x_tangential"] = t->second.seconds / s;
    if (const auto q = measured.find("occt_quasi_uniform/" + tol); q != measured.end())
      r.counters["x_quasi_uniform"] = q->second.seconds / s;
  }

 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    const double n = static_cast<double>(edges().size());
    std::printf("\n%zu B-spline edges; CPU microseconds per edge, total points, edges that threw\n", edges().size());
    std::printf("%-6s %24s %24s %24s %10s %10s\n", "tol", "castel", "TangentialDeflection", "QuasiUniformDeflection",
                "x_tangent", "x_quasi");
    for (const char* tol : {"1e-3", "1e-4"}) {
      const auto c = measured.find(std::string("castel/") + tol);
      const auto t = measured.find(std::string("occt_tangential/") + tol);
      const auto q = measured.find(std::string("occt_quasi_uniform/") + tol);
      if (c == measured.end() || t == measured.end() || q == measured.end()) continue;
      const auto cell = [&](const Measured& x) {
        static char buf[4][64];
        static int k = 0;
        k = (k + 1) % 4;
        std::snprintf(buf[k], sizeof buf[k], "%7.2f us %8.0f pts %3.0f", 1e6 * x.seconds / n, x.points, x.failed);
        return buf[k];
      };
      std::printf("%-6s %24s %24s %24s %9.2fx %9.2fx\n", tol, cell(c->second), cell(t->second), cell(q->second),
                  t->second.seconds / c->second.seconds, q->second.seconds / c->second.seconds);
    }
    std::printf("x_tangent, x_quasi: OCCT's time over castel's (the issue's target: x_tangent >= 2)\n");
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  Message::DefaultMessenger()->ChangePrinters().Clear();
  if (edges().empty()) {
    std::fprintf(stderr, "no B-spline edge in the .stp or .igs files of %s: set CASTEL_REAL_DATA\n",
                 real_data_dir().c_str());
    return 1;
  }
  for (const auto& [name, rel] : {std::pair{"1e-3", 1e-3}, std::pair{"1e-4", 1e-4}}) {
    const std::string n = name;
    // OCCT first, so that castel's row can carry the ratios.
    benchmark::RegisterBenchmark(("occt_tangential/" + n).c_str(), bench_tessellation, Method::tangential, rel)
        ->Unit(benchmark::kMillisecond)->MinTime(0.5);
    benchmark::RegisterBenchmark(("occt_quasi_uniform/" + n).c_str(), bench_tessellation, Method::quasi_uniform, rel)
        ->Unit(benchmark::kMillisecond)->MinTime(0.5);
    benchmark::RegisterBenchmark(("castel/" + n).c_str(), bench_tessellation, Method::castel, rel)
        ->Unit(benchmark::kMillisecond)->MinTime(0.5);
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
