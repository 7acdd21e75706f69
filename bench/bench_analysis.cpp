// Continuity analysis against OCCT reading the real files (issue "castel 5/10": analysing a
// file adds at most 20% to the time OCCT takes to read it). For each file, in one run:
//   occt_read/F          STEPControl_Reader or IGESControl_Reader: ReadFile, TransferRoots,
//                        OneShape (what read_model does before its conversion);
//   castel_read_model/F  castel::occt::read_model: the same reading plus conversion;
//   castel_analysis/F    knot_continuity and seam_continuity of every curve, chain_continuity
//                        of every wire, on the model already read (tests/test_occt_continuity's
//                        analyse); castel_knots/F, castel_seams/F, castel_chains/F are its parts.
// The analysis rows carry of_occt_read = analysis / occt_read and of_read_model = analysis /
// read_model (CPU time); a summary table per file and over all files follows the runs.
// Files: $CASTEL_REAL_DATA, else ../shared/data/real beside the repository.
#include <benchmark/benchmark.h>

#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Reader.hxx>
#include <TopoDS_Shape.hxx>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "castel/curve_continuity.hpp"
#include "castel/error.hpp"
#include "castel/occt/model.hpp"
#include "real_files.hpp"
#include "run_reporter.hpp"

namespace {

namespace fs = std::filesystem;

using castel::bench::real_data_dir;
using castel::bench::real_files;

// OCCT's reading alone, with the setting read_model reads IGES with (B-splines whole, not
// split at C0 knots: otherwise OCCT makes other edges than read_model's) and its default
// healing (read_model's default, heal = true).
TopoDS_Shape occt_read(const fs::path& path) {
  if (path.extension() == ".stp") {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) throw castel::Error(path.string() + ": OCCT cannot read it");
    reader.TransferRoots();
    return reader.OneShape();
  }
  IGESControl_Reader reader;
  Interface_Static::SetIVal("read.iges.bspline.continuity", 0);
  if (reader.ReadFile(path.c_str()) != IFSelect_RetDone) throw castel::Error(path.string() + ": OCCT cannot read it");
  reader.TransferRoots();
  return reader.OneShape();
}

struct Counts {
  int joints = 0, knots = 0, seams = 0;
  int g1 = 0, g2 = 0, cusps = 0, gaps = 0;
  int c0_knots = 0, c0_knots_g1 = 0;
  int not_finite = 0;
};

bool finite(const castel::JointContinuity& j) {
  return std::isfinite(j.gap) && std::isfinite(j.angle_deg) && !std::isnan(j.curvature_in) &&
         !std::isnan(j.curvature_out) && std::isfinite(j.curvature_rel) && std::isfinite(j.curvature_vector_rel) &&
         std::isfinite(j.curvature_rate_rel) && j.G >= -1 && j.G <= 3 && j.C >= -1 && j.C <= 3;
}

void count(const castel::JointContinuity& j, Counts& c) {
  c.not_finite += !finite(j);
  c.g1 += j.G >= 1;
  c.g2 += j.G >= 2;
  c.cusps += j.reason == "cusp: the tangent reverses";
  c.gaps += j.G == -1;
}

void analyse_knots(const castel::occt::Model& m, Counts& c) {
  for (const auto& mc : m.curves)
    for (const auto& k : castel::knot_continuity(mc.curve)) {
      ++c.knots;
      count(k.joint, c);
      if (k.multiplicity >= mc.curve.degree()) {
        ++c.c0_knots;
        c.c0_knots_g1 += k.joint.G >= 1;
      }
    }
}

void analyse_seams(const castel::occt::Model& m, Counts& c) {
  for (const auto& mc : m.curves)
    if (const auto s = castel::seam_continuity(mc.curve)) {
      ++c.seams;
      count(*s, c);
    }
}

void analyse_chains(const castel::occt::Model& m, Counts& c) {
  for (const auto& w : m.wires) {
    std::vector<castel::ChainLink<3>> links;
    for (std::size_t i = 0; i < w.curves.size(); ++i) links.push_back({&m.curves[w.curves[i]].curve, w.reversed[i]});
    for (const auto& j : castel::chain_continuity(links, w.closed)) {
      ++c.joints;
      count(j, c);
    }
  }
}

// tests/test_occt_continuity.cpp's analyse: every knot and seam, then the wires.
Counts analyse(const castel::occt::Model& m) {
  Counts c;
  analyse_knots(m, c);
  analyse_seams(m, c);
  analyse_chains(m, c);
  return c;
}

// Each file's model, read once (Google Benchmark calls a benchmark several times).
std::map<std::string, castel::occt::Model>& models() {
  static std::map<std::string, castel::occt::Model> m;
  return m;
}

const castel::occt::Model& model_of(const fs::path& path) {
  auto& m = models();
  auto it = m.find(path.string());
  if (it == m.end()) it = m.emplace(path.string(), castel::occt::read_model(path.string())).first;
  return it->second;
}

std::map<std::string, Counts>& counts_by_file() {
  static std::map<std::string, Counts> c;
  return c;
}

void bench_occt_read(benchmark::State& state, const fs::path& path) {
  try {
    for (auto _ : state) benchmark::DoNotOptimize(occt_read(path));
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

void bench_read_model(benchmark::State& state, const fs::path& path) {
  try {
    for (auto _ : state) {
      auto m = castel::occt::read_model(path.string());
      benchmark::DoNotOptimize(m.curves.data());
      if (models().count(path.string()) == 0) models().emplace(path.string(), std::move(m));
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

void bench_analysis(benchmark::State& state, const fs::path& path) {
  try {
    const auto& m = model_of(path);
    Counts c;
    for (auto _ : state) {
      c = analyse(m);
      benchmark::DoNotOptimize(c);
    }
    counts_by_file()[path.filename().string()] = c;
    state.counters["curves"] = static_cast<double>(m.curves.size());
    state.counters["joints"] = c.joints + c.knots + c.seams;
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

template <void (*Part)(const castel::occt::Model&, Counts&)>
void bench_part(benchmark::State& state, const fs::path& path) {
  try {
    const auto& m = model_of(path);
    for (auto _ : state) {
      Counts c;
      Part(m, c);
      benchmark::DoNotOptimize(c);
    }
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
  }
}

// The console output with each analysis row's ratios to the readings of the same file, and
// the summary at the end.
class RatioReporter : public castel::bench::RunReporter {
 protected:
  void on_run(Run& r, const std::string& name, double s) override {
    const auto slash = name.find('/');
    const std::string kind = name.substr(0, slash), file = name.substr(slash + 1);
    if (kind.rfind("castel_", 0) != 0 || kind == "castel_read_model") return;
    if (const auto a = seconds_.find("occt_read/" + file); a != seconds_.end() && a->second > 0)
      r.counters["of_occt_read"] = s / a->second;
    if (const auto c = seconds_.find("castel_read_model/" + file); c != seconds_.end() && c->second > 0)
      r.counters["of_read_model"] = s / c->second;
  }

 public:
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\n%-30s %11s %11s %11s %8s %8s | %6s %6s %6s\n", "file (CPU ms per read)", "occt_read",
                "read_model", "analysis", "b/a", "b/c", "knots", "seams", "chains");
    double sa = 0, sb = 0, sc = 0, worst = 0;
    std::string worst_file;
    double parts[3] = {0, 0, 0};
    Counts total;
    int files = 0, over = 0;
    for (const auto& [name, b] : seconds_) {
      if (name.rfind("castel_analysis/", 0) != 0) continue;
      const std::string file = name.substr(name.find('/') + 1);
      const auto a = seconds_.find("occt_read/" + file), c = seconds_.find("castel_read_model/" + file);
      if (a == seconds_.end() || c == seconds_.end()) continue;
      double part[3];
      const char* part_names[3] = {"castel_knots/", "castel_seams/", "castel_chains/"};
      for (int k = 0; k < 3; ++k) {
        const auto p = seconds_.find(part_names[k] + file);
        part[k] = p == seconds_.end() ? NAN : p->second / b;
        if (p != seconds_.end()) parts[k] += p->second;
      }
      ++files;
      sa += a->second, sb += b, sc += c->second;
      const double ratio = b / a->second;
      over += ratio > 0.2;
      if (ratio > worst) worst = ratio, worst_file = file;
      std::printf("%-30s %11.3f %11.3f %11.3f %7.1f%% %7.1f%% | %5.0f%% %5.0f%% %5.0f%%%s\n", file.c_str(),
                  1e3 * a->second, 1e3 * c->second, 1e3 * b, 100 * ratio, 100 * b / c->second, 100 * part[0],
                  100 * part[1], 100 * part[2], ratio > 0.2 ? "  > 20%" : "");
      if (const auto n = counts_by_file().find(file); n != counts_by_file().end()) {
        const Counts& x = n->second;
        total.joints += x.joints, total.knots += x.knots, total.seams += x.seams, total.g1 += x.g1;
        total.g2 += x.g2, total.not_finite += x.not_finite;
      }
    }
    if (files == 0) return;
    std::printf("%-30s %11.3f %11.3f %11.3f %7.1f%% %7.1f%% | %5.0f%% %5.0f%% %5.0f%%\n", "total", 1e3 * sa,
                1e3 * sc, 1e3 * sb, 100 * sb / sa, 100 * sb / sc, 100 * parts[0] / sb, 100 * parts[1] / sb,
                100 * parts[2] / sb);
    std::printf("b/a = analysis / occt_read, b/c = analysis / read_model; knots, seams, chains: each part's time "
                "as a share of the analysis (timed apart)\n");
    std::printf("%d files; analysis above 20%% of OCCT's reading on %d; worst %.1f%% (%s)\n", files, over,
                100 * worst, worst_file.c_str());
    std::printf("analysed: %d joints, %d knots, %d seams; G1 %d, G2 %d; %d with non-finite values "
                "(all 40 files, as test_occt_continuity records: 13196, 14475, 170; G1 16321, G2 14037; 0)\n",
                total.joints, total.knots, total.seams, total.g1, total.g2, total.not_finite);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // OCCT's messages would go to stdout, between the rows (read_model captures its own).
  Message::DefaultMessenger()->ChangePrinters().Clear();
  const auto files = real_files();
  if (files.empty()) {
    std::fprintf(stderr, "no .stp or .igs file in %s: set CASTEL_REAL_DATA\n", real_data_dir().c_str());
    return 1;
  }
  // OCCT's first reading of each format loads its protocol and resources: not any file's cost.
  for (const char* ext : {".stp", ".igs"})
    for (const auto& f : files)
      if (f.extension() == ext) {
        try {
          occt_read(f);
        } catch (const std::exception&) {
        }
        break;
      }
  for (const auto& f : files) {
    const std::string n = f.filename().string();
    // Each file's readings and analysis run one after another, so that they see the same load.
    benchmark::RegisterBenchmark(("occt_read/" + n).c_str(), bench_occt_read, f)->Unit(benchmark::kMillisecond)->MinTime(0.3);
    benchmark::RegisterBenchmark(("castel_read_model/" + n).c_str(), bench_read_model, f)
        ->Unit(benchmark::kMillisecond)->MinTime(0.3);
    benchmark::RegisterBenchmark(("castel_analysis/" + n).c_str(), bench_analysis, f)
        ->Unit(benchmark::kMillisecond)->MinTime(0.2);
    benchmark::RegisterBenchmark(("castel_knots/" + n).c_str(), bench_part<analyse_knots>, f)
        ->Unit(benchmark::kMillisecond)->MinTime(0.1);
    benchmark::RegisterBenchmark(("castel_seams/" + n).c_str(), bench_part<analyse_seams>, f)
        ->Unit(benchmark::kMillisecond)->MinTime(0.1);
    benchmark::RegisterBenchmark(("castel_chains/" + n).c_str(), bench_part<analyse_chains>, f)
        ->Unit(benchmark::kMillisecond)->MinTime(0.1);
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
