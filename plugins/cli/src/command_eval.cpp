// castel eval FILE (--at T[,T...] | --n N) [--derivs K] [--curve SEL] [--format json|csv]
#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "castel/curve_sampling.hpp"
#include "castel/document.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "input_options.hpp"

namespace castel::cli {

namespace {

struct EvalOptions {
  std::string file;
  std::vector<double> at;
  int n = 0;
  int derivs = 0;
  std::string curve;
  std::string format = "json";
  std::string extrapolate = "error";
  std::string output;
  InputOptions input;
};

struct Sample {
  double t;
  bool extrapolated;
  std::vector<std::vector<double>> d;
};

struct CurveSamples {
  std::string name;
  std::size_t index;
  std::string kind;
  std::vector<Sample> samples;
};

template <int D>
std::vector<CurveSamples> evaluate_document(const DocumentOf<D>& doc, const EvalOptions& o) {
  const Extrapolation policy = parse_extrapolation(o.extrapolate);
  std::vector<std::size_t> chosen;
  if (!o.curve.empty())
    chosen.push_back(doc.select(o.curve));
  else
    for (std::size_t i = 0; i < doc.curves.size(); ++i) chosen.push_back(i);
  std::vector<CurveSamples> out;
  for (std::size_t index : chosen) {
    const auto& c = doc.curves[index];
    const Domain dom = domain_of<D>(c.curve);
    const auto params = o.n > 0 ? uniform_parameters(dom, static_cast<std::size_t>(o.n)) : o.at;
    CurveSamples cs{c.name.empty() ? std::to_string(index) : c.name, index, kind_name(c.source), {}};
    for (std::size_t i = 0; i < params.size(); ++i) {
      const double t = params[i];
      std::vector<Vec<D>> d;
      try {
        d = derivatives_of<D>(c.curve, t, o.derivs, policy);
      } catch (const Error& e) {
        const std::string what = e.what();
        throw Error("curve " + cs.name + ": --at[" + std::to_string(i) + "]: " + what +
                    (what.find("outside the domain") != std::string::npos
                         ? "; give parameters inside it, or --extrapolate clamp or extend"
                         : what.find("NaN") != std::string::npos ? "; give numbers: --at 0,0.5,1" : ""));
      }
      Sample s{t, !dom.contains(t), {}};
      for (const auto& v : d) {
        for (int j = 0; j < D; ++j)
          if (!std::isfinite(v[j]))
            throw Error("curve " + cs.name + " at t = " + fmt_number(t) +
                        ": the evaluation overflowed (a value is " + fmt_number(v[j]) + ")");
        s.d.emplace_back(v.c.begin(), v.c.end());
      }
      cs.samples.push_back(std::move(s));
    }
    out.push_back(std::move(cs));
  }
  return out;
}

std::string as_json(const std::vector<CurveSamples>& all, int derivs) {
  nlohmann::json curves = nlohmann::json::array();
  for (const auto& c : all) {
    nlohmann::json samples = nlohmann::json::array();
    for (const auto& s : c.samples) {
      nlohmann::json j = {{"t", s.t}, {"d", s.d}};
      if (s.extrapolated) j["extrapolated"] = true;
      samples.push_back(std::move(j));
    }
    curves.push_back({{"name", c.name}, {"index", c.index}, {"kind", c.kind}, {"samples", std::move(samples)}});
  }
  return nlohmann::json{{"derivs", derivs}, {"curves", std::move(curves)}}.dump(2) + "\n";
}

std::string as_csv(const std::vector<CurveSamples>& all, int derivs, int dim) {
  static const char* axes = "xyz";
  std::string out = "curve,t,extrapolated";
  for (int k = 0; k <= derivs; ++k)
    for (int j = 0; j < dim; ++j)
      out += k == 0 ? fmt::format(",{}", axes[j]) : fmt::format(",d{}{}", k, axes[j]);
  out += "\n";
  for (const auto& c : all)
    for (const auto& s : c.samples) {
      std::string name = c.name;
      if (name.find_first_of(",\"\n") != std::string::npos) {  // RFC 4180 quoting
        std::string q = "\"";
        for (char ch : name) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
        name = q + "\"";
      }
      out += fmt::format("{},{},{}", name, s.t, s.extrapolated ? 1 : 0);
      for (const auto& v : s.d)
        for (double x : v) out += fmt::format(",{}", x);
      out += "\n";
    }
  return out;
}

}  // namespace

Action add_eval(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* sub = app.add_subcommand("eval", "Evaluate curves: points and derivatives at given parameters");
  sub->footer(
      "Examples:\n"
      "  castel eval data/samples/lecture.json --n 5 --derivs 2 --curve hood\n"
      "  castel eval part.igs --at 0,0.5,1 --curve 12 --format csv");
  sub->add_option("FILE", o->file, "curve document (.json), STEP, IGES or BREP file")->required();
  add_input_options(*sub, o->input);
  auto* at = sub->add_option("--at", o->at, "parameters, comma-separated: --at 0,0.5,1")->delimiter(',');
  auto* n = sub->add_option("--n", o->n, "N parameters evenly spaced over each curve's domain, ends included")
                ->check(CLI::Range(2, 10'000'000));
  at->excludes(n);
  n->excludes(at);
  sub->add_option("--derivs", o->derivs, "derivatives 1..K as well as the point (default 0)")
      ->check(CLI::Range(0, 64));
  sub->add_option("--curve", o->curve, "one curve, by name or 0-based index (default: all)");
  sub->add_option("--format", o->format, "json or csv (default json)")->check(CLI::IsMember({"json", "csv"}));
  sub->add_option("--extrapolate", o->extrapolate,
                  "outside a curve's domain: error, clamp or extend (default error); extended samples "
                  "are flagged")
      ->check(CLI::IsMember({"error", "clamp", "extend"}));
  sub->add_option("-o,--output", o->output, "write to this file instead of standard output");
  return [o, at, n]() {
    if (at->count() == 0 && n->count() == 0) throw Error("eval needs --at T[,T...] or --n N; e.g. castel eval " + o->file + " --n 5");
    const Document doc = read_input(o->file, o->input);
    const int dim = doc.index() == 0 ? 2 : 3;
    const auto samples = std::visit([&](const auto& d) { return evaluate_document(d, *o); }, doc);
    write_output(o->output, o->format == "csv" ? as_csv(samples, o->derivs, dim) : as_json(samples, o->derivs));
    return 0;
  };
}

}  // namespace castel::cli
