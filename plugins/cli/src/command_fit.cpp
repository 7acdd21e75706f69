// castel fit POINTS [--degree P] (--interpolate | --tol X | --poles N)
//            [--parametrization P] -o OUT
// Writes the fitted B-spline as a curve document and reports the lecture's approximation
// error: E = sum of e_i and the largest e_i, e_i = |F(x_i) - f(x_i)|.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "castel/approximation.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/interpolation.hpp"
#include "castel/json/document_json.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "option_checks.hpp"
#include "point_input.hpp"

namespace castel::cli {

namespace {

struct FitOptions {
  std::string points, output;
  int degree = 3;
  double tol = 0.0;
  int poles = 0;
  bool interpolate = false;
  std::string parametrization = "chord";
  std::string format = "text";
  std::string name = "fit";
};

template <int D>
Fit<D> fit(const PointSet<D>& set, const FitOptions& o, bool interpolate_, bool by_tolerance) {
  const Parametrization p = parse_parametrization(o.parametrization);
  if (interpolate_) {
    InterpolationOptions<D> options;
    options.degree = o.degree;
    options.parametrization = p;
    options.params = set.params;
    return interpolate(set.points, options);
  }
  ApproximationOptions<D> options;
  options.degree = o.degree;
  options.parametrization = p;
  options.params = set.params;
  if (by_tolerance) return approximate_to_tolerance(set.points, o.tol, options);
  return approximate(set.points, o.poles, options);
}

template <int D>
std::string report(const Fit<D>& f, std::size_t point_count, const FitOptions& o) {
  const auto& c = f.curve;
  if (o.format == "json")
    return nlohmann::json{{"points", point_count},
                          {"degree", c.degree()},
                          {"poles", c.pole_count()},
                          {"error", {{"total", f.error.total}, {"max", f.error.max}, {"max_index", f.error.max_index}}},
                          {"params", f.params}}
               .dump(2) +
           "\n";
  return fmt::format(
      "fit: {} points, degree {}, {} poles\n"
      "error: E = sum of e_i = {}, max e_i = {} at points[{}] (e_i = |F(t_i) - P_i|)\n",
      point_count, c.degree(), c.pole_count(), fmt_number(f.error.total), fmt_number(f.error.max),
      f.error.max_index);
}

}  // namespace

Action add_fit(CLI::App& app) {
  auto o = std::make_shared<FitOptions>();
  CLI::App* sub = app.add_subcommand(
      "fit", "Fit a B-spline to points: interpolation, a number of poles, or a tolerance");
  sub->footer(
      "Examples:\n"
      "  castel fit points.csv --degree 3 --tol 0.01 -o fit.json\n"
      "  castel fit points.json --interpolate --parametrization centripetal -o fit.json");
  sub->add_option("POINTS", o->points, "points: .csv (x,y[,z] per line, optional header with t) or .json")
      ->required();
  sub->add_option("--degree", o->degree, "degree (default 3)")->check(CLI::Range(1, 25));
  auto* interp = sub->add_flag("--interpolate", o->interpolate, "pass through every point");
  auto* tol = sub->add_option("--tol", o->tol, "largest distance e_i allowed, in model units")
                  ->check(positive_number("--tol 0.01"));
  auto* poles = sub->add_option("--poles", o->poles, "least squares with this many poles")
                    ->check(CLI::Range(2, 1'000'000));
  interp->excludes(tol)->excludes(poles);
  tol->excludes(poles);
  sub->add_option("--parametrization", o->parametrization, "uniform, chord (default) or centripetal")
      ->check(CLI::IsMember({"uniform", "chord", "centripetal"}));
  sub->add_option("-o,--output", o->output, "output curve document (.json, or .stp .igs .brep), '-' for standard output")
      ->required();
  sub->add_option("--name", o->name, "name of the fitted curve (default fit)");
  sub->add_option("--format", o->format, "report as text (default) or json")
      ->check(CLI::IsMember({"text", "json"}));
  return [o, interp, tol, poles]() {
    if (interp->count() + tol->count() + poles->count() != 1)
      throw Error("fit needs one of --interpolate, --tol X, --poles N; e.g. castel fit " + o->points + " --tol 0.01 -o " + o->output);
    if (tol->count() > 0 && !(std::isfinite(o->tol) && o->tol > 0))
      throw Error("--tol " + fmt_number(o->tol) + " must be a finite number > 0; e.g. --tol 0.01");
    require_document_output(o->output, "fit", true);
    const auto set = read_points(o->points);
    std::string text;
    const Document doc = std::visit(
        [&](const auto& s) -> Document {
          constexpr int D = std::decay_t<decltype(s.points[0])>::dimension;
          if (poles->count() > 0) {
            if (o->poles < o->degree + 1)
              throw Error("--poles " + std::to_string(o->poles) + ": degree " + std::to_string(o->degree) +
                          " needs at least " + std::to_string(o->degree + 1) + "; give more --poles or a lower --degree");
            if (static_cast<std::size_t>(o->poles) > s.points.size())
              throw Error("--poles " + std::to_string(o->poles) + ": at most one per point, and " +
                          o->points + " has " + std::to_string(s.points.size()) + "; give --poles " +
                          std::to_string(s.points.size()) + " or fewer, or --interpolate");
          }
          Fit<D> f = [&] {
            try {
              return fit<D>(s, *o, interp->count() > 0, tol->count() > 0);
            } catch (const Error& e) {
              throw Error(o->points + ": " + e.what());
            }
          }();
          text = report(f, s.points.size(), *o);
          DocumentOf<D> out;
          const auto& c = f.curve;
          out.curves.emplace_back(o->name, BSplineSource<D>{c.degree(), c.knots(), c.poles(), c.weights(), false});
          return out;
        },
        set);
    write_document_output(o->output, doc);
    (o->output == "-" ? std::cerr : std::cout) << text;
    return 0;
  };
}

}  // namespace castel::cli
