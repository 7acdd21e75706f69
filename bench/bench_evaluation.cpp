// Evaluation, D0 and D2, at sorted and random parameters: castel's batch evaluator
// (BSplineEvaluator) and single-point calls against OCCT (Geom_BSplineCurve,
// GeomAdaptor_Curve, Geom_BezierCurve), SISL (s1227 left-hand, s1221 right-hand
// evaluation, with the knot interval hint carried from call to call) and Boost.Math's
// cardinal_cubic_b_spline (a scalar interpolant: three of them, for x, y and z, built to be
// the same uniform cubic), and storing 3 doubles per point as the floor. Every library
// evaluates identical curves at identical parameters into the same kind of buffer, and all
// are checked against castel's compensated reference before anything is timed.
#include <benchmark/benchmark.h>
#include <sisl.h>

#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <array>
#include <boost/math/interpolators/cardinal_cubic_b_spline.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "castel/batch_evaluation.hpp"
#include "castel/bezier.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/bspline.hpp"
#include "castel/occt/bezier_conversion.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "run_reporter.hpp"

namespace {

using castel::Vec3;

// Libraries must agree to this fraction of each order's largest |coordinate| (OCCT and
// SISL evaluate in plain double: some 1e-14; Boost solves for its coefficients: 1e-12).
constexpr double agreement = 1e-9;

struct Case {
  std::string name;
  castel::BSpline<3> curve;
  std::optional<castel::Bezier<3>> bezier;  // the Bézier row: curve is to_bspline of it
  std::unique_ptr<castel::BSplineEvaluator<3>> evaluator;
  Handle(Geom_BSplineCurve) geom;
  Handle(Geom_BezierCurve) geom_bezier;
  std::unique_ptr<GeomAdaptor_Curve> adaptor;
  SISLCurve* sisl = nullptr;
  std::vector<boost::math::interpolators::cardinal_cubic_b_spline<double>> boost;  // x, y, z
};

std::vector<Vec3> random_poles(unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-100, 100);
  std::vector<Vec3> poles(static_cast<std::size_t>(count));
  for (auto& p : poles) p = {{coord(rng), coord(rng), coord(rng)}};
  return poles;
}

// Clamped, uniform interior knots 1, 2, ...: the domain [0, count - degree].
castel::BSpline<3> uniform_bspline(int degree, int count, unsigned seed, bool rational) {
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, 0.0);
  for (int i = 1; i < count - degree; ++i) knots.push_back(i);
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, static_cast<double>(count - degree));
  std::vector<double> w;
  if (rational) {
    std::mt19937 rng(seed + 1);
    std::uniform_real_distribution<double> weight(0.5, 2);
    for (int i = 0; i < count; ++i) w.push_back(weight(rng));
  }
  return castel::BSpline<3>(degree, knots, random_poles(seed, count), w);
}

void finish(Case& c) {
  c.evaluator = std::make_unique<castel::BSplineEvaluator<3>>(c.curve);
  if (c.bezier) {
    c.geom_bezier = castel::occt::to_occt(*c.bezier);
    c.adaptor = std::make_unique<GeomAdaptor_Curve>(c.geom_bezier);
  } else {
    c.geom = castel::occt::to_occt(c.curve);
    c.adaptor = std::make_unique<GeomAdaptor_Curve>(c.geom);
  }
  // SISL: kind 1 polynomial, 2 rational with the coefficients premultiplied (w P, w).
  const bool rational = c.curve.is_rational();
  std::vector<double> knots = c.curve.knots(), coefficients;
  for (int i = 0; i < c.curve.pole_count(); ++i) {
    const double w = c.curve.weight(i);
    for (int k = 0; k < 3; ++k) coefficients.push_back(rational ? w * c.curve.poles()[static_cast<std::size_t>(i)][k]
                                                                : c.curve.poles()[static_cast<std::size_t>(i)][k]);
    if (rational) coefficients.push_back(w);
  }
  c.sisl = newCurve(c.curve.pole_count(), c.curve.degree() + 1, knots.data(), coefficients.data(), rational ? 2 : 1, 3, 1);
}

std::vector<std::unique_ptr<Case>> make_cases() {
  std::vector<std::unique_ptr<Case>> cases;
  const auto add = [&](std::string name, castel::BSpline<3> curve) {
    cases.push_back(std::make_unique<Case>(Case{std::move(name), std::move(curve), {}, {}, {}, {}, {}, nullptr, {}}));
    return cases.back().get();
  };
  Case* cubic = add("cubic", uniform_bspline(3, 64, 11, false));
  // Boost: the cubic spline with knots at the integers interpolating the curve there, with
  // its end derivatives: the same C2 cubic on the same knots (64 conditions, 64 poles).
  for (int k = 0; k < 3; ++k) {
    std::vector<double> f;
    for (int i = 0; i <= 61; ++i) f.push_back(cubic->curve.evaluate(i)[static_cast<std::size_t>(k)]);
    cubic->boost.emplace_back(f.data(), f.size(), 0.0, 1.0, cubic->curve.derivatives(0, 1)[1][static_cast<std::size_t>(k)],
                              cubic->curve.derivatives(61, 1)[1][static_cast<std::size_t>(k)]);
  }
  add("degree7", uniform_bspline(7, 64, 12, false));
  add("rational", uniform_bspline(3, 64, 11, true));
  const castel::Bezier<3> bezier(random_poles(14, 8));
  Case* b = add("bezier7", castel::to_bspline(bezier));
  b->bezier = bezier;
  for (auto& c : cases) finish(*c);
  return cases;
}

std::vector<double> parameters(const Case& c, bool sorted, std::size_t n) {
  const castel::Domain dom = c.curve.domain();
  std::vector<double> t(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> in(dom.first, dom.last);
  for (std::size_t i = 0; i < n; ++i)
    t[i] = sorted ? dom.first + dom.length() * (static_cast<double>(i) + 0.5) / static_cast<double>(n) : in(rng);
  return t;
}

Vec3 vec(const gp_Pnt& p) { return {{p.X(), p.Y(), p.Z()}}; }
Vec3 vec(const gp_Vec& v) { return {{v.X(), v.Y(), v.Z()}}; }

// One library: out gets 1 (D0) or 3 (D2: point, first, second derivative) vectors per t.
using Runner = std::function<void(const Case&, const std::vector<double>&, int, std::vector<Vec3>&)>;

void castel_batch(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  if (order == 0)
    c.evaluator->evaluate(t, out);
  else
    c.evaluator->derivatives(t, order, out);
}

void castel_point(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (order == 0) {
      out[i] = c.bezier ? c.bezier->evaluate(t[i]) : c.curve.evaluate(t[i]);
    } else {
      const auto d = c.bezier ? c.bezier->derivatives(t[i], order) : c.curve.derivatives(t[i], order);
      for (int j = 0; j <= order; ++j) out[3 * i + static_cast<std::size_t>(j)] = d[static_cast<std::size_t>(j)];
    }
  }
}

void castel_evaluator_point(const Case& c, const std::vector<double>& t, int, std::vector<Vec3>& out) {
  for (std::size_t i = 0; i < t.size(); ++i) out[i] = c.evaluator->evaluate(t[i]);
}

template <class Curve>
void occt_run(const Curve& g, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  gp_Pnt p;
  gp_Vec v1, v2;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (order == 0) {
      g.D0(t[i], p);
      out[i] = vec(p);
    } else {
      g.D2(t[i], p, v1, v2);
      out[3 * i] = vec(p), out[3 * i + 1] = vec(v1), out[3 * i + 2] = vec(v2);
    }
  }
}

void occt_geom(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  if (c.bezier)
    occt_run(*c.geom_bezier, t, order, out);
  else
    occt_run(*c.geom, t, order, out);
}

void occt_adaptor(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  occt_run(*c.adaptor, t, order, out);
}

template <bool left>
void sisl_run(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  int interval = 0, status = 0;
  double d[9];
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (left)
      s1227(c.sisl, order, t[i], &interval, d, &status);
    else
      s1221(c.sisl, order, t[i], &interval, d, &status);
    for (int j = 0; j <= order; ++j)
      out[(order == 0 ? 1 : 3) * i + static_cast<std::size_t>(j)] = {{d[3 * j], d[3 * j + 1], d[3 * j + 2]}};
  }
}

void boost_cardinal(const Case& c, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      if (order == 0) {
        out[i][k] = c.boost[k](t[i]);
      } else {
        out[3 * i][k] = c.boost[k](t[i]);
        out[3 * i + 1][k] = c.boost[k].prime(t[i]);
        out[3 * i + 2][k] = c.boost[k].double_prime(t[i]);
      }
    }
  }
}

void store_floor(const Case&, const std::vector<double>& t, int order, std::vector<Vec3>& out) {
  const std::size_t per = order == 0 ? 1 : 3;
  for (std::size_t i = 0; i < t.size(); ++i)
    for (std::size_t j = 0; j < per; ++j) out[per * i + j] = {{t[i], t[i], t[i]}};
}

// Every library against BSpline::derivatives (compensated) on the first 2000 parameters.
void check_agreement(const Case& c, const std::vector<double>& t, int order, const std::string& library,
                     const Runner& run) {
  const std::size_t n = std::min<std::size_t>(t.size(), 2000), per = order == 0 ? 1 : 3;
  const std::vector<double> head(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(n));
  std::vector<Vec3> out(n * per);
  run(c, head, order, out);
  std::vector<std::vector<Vec3>> ref;
  double scale[3] = {0, 0, 0};
  for (double x : head) {
    ref.push_back(c.curve.derivatives(x, order));
    for (std::size_t j = 0; j < per; ++j) scale[j] = std::max(scale[j], castel::max_abs(ref.back()[j]));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < per; ++j) {
      const double d = castel::max_abs(out[per * i + j] - ref[i][j]);
      if (!(d <= agreement * scale[j])) {
        std::fprintf(stderr, "%s disagrees with castel's reference on %s, order %zu, at t = %.17g: by %g (%g of the scale)\n",
                     library.c_str(), c.name.c_str(), j, head[i], d, d / scale[j]);
        std::exit(1);
      }
    }
}

// castel rows get their speed-up over OCCT's rows of the same case from the same run.
class RatioReporter : public castel::bench::RunReporter {
 protected:
  void on_run(Run& r, const std::string& name, double s) override {
    const auto slash = name.rfind('/');
    const std::string prefix = name.substr(0, slash), library = name.substr(slash + 1);
    if (library.rfind("castel", 0) != 0 || !(s > 0)) return;
    if (const auto g = seconds_.find(prefix + "/occt_geom"); g != seconds_.end()) r.counters["x_geom"] = g->second / s;
    if (const auto a = seconds_.find(prefix + "/occt_adaptor"); a != seconds_.end()) r.counters["x_adaptor"] = a->second / s;
    if (const auto f = seconds_.find(prefix + "/store_floor"); f != seconds_.end()) r.counters["x_floor"] = f->second / s;
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static const auto cases = make_cases();
  struct Library {
    const char* name;
    Runner run;
    bool d2, cubic_only;
  };
  const std::vector<Library> libraries{
      {"store_floor", store_floor, true, true},
      {"occt_geom", occt_geom, true, false},
      {"occt_adaptor", occt_adaptor, true, false},
      {"sisl_s1227", sisl_run<true>, true, false},
      {"sisl_s1221", sisl_run<false>, true, false},
      {"boost_cardinal", boost_cardinal, true, true},
      {"castel_point", castel_point, true, false},
      {"castel_evaluator_point", castel_evaluator_point, false, false},
      {"castel_batch", castel_batch, true, false},
  };
  for (const auto& c : cases)
    for (int order : {0, 2})
      for (bool sorted : {true, false}) {
        // 10^6 points for the sorted D0 row (the target), 10^5 elsewhere.
        const std::size_t n = order == 0 && sorted ? 1000000 : 100000;
        const auto t = std::make_shared<const std::vector<double>>(parameters(*c, sorted, n));
        for (const auto& lib : libraries) {
          if ((order == 2 && !lib.d2) || (lib.cubic_only && c->name != "cubic")) continue;
          const std::string name =
              c->name + (order == 0 ? "/D0" : "/D2") + (sorted ? "/sorted/" : "/random/") + lib.name;
          if (std::string(lib.name) != "store_floor") check_agreement(*c, *t, order, name, lib.run);
          const Case* cp = c.get();
          const Runner run = lib.run;
          benchmark::RegisterBenchmark(name.c_str(), [cp, t, order, run](benchmark::State& state) {
            std::vector<Vec3> out(t->size() * (order == 0 ? 1 : 3));
            for (auto _ : state) {
              run(*cp, *t, order, out);
              benchmark::DoNotOptimize(out.data());
              benchmark::ClobberMemory();
            }
            state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(t->size()));
          });
        }
      }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  for (const auto& c : cases) freeCurve(c->sisl);
  return 0;
}
