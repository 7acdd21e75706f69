// castel convert IN OUT [--to keep|bspline|bezier] [--tol X]: between curve documents and
// STEP, IGES and BREP files, every curve as it is or in its canonical form.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <set>
#include <string>

#include "castel/canonical_conversion.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "input_options.hpp"
#include "option_checks.hpp"

namespace castel::cli {

namespace {

struct ConvertOptions {
  std::string input, output;
  std::string to;  // keep, bspline or bezier; unset: keep when a side is a STEP, IGES or BREP file
  double tol = -1.0;  // < 0: exact conversions only, no knot removal
  InputOptions input_options;
};

template <int D>
BSplineSource<D> source_of(const BSpline<D>& c) {
  return {c.degree(), c.knots(), c.poles(), c.weights(), false};  // as_bspline clamps
}

std::string label(const std::string& name, std::size_t index) {
  return name.empty() ? std::to_string(index) : name;
}

template <int D>
DocumentOf<D> convert(const DocumentOf<D>& in, const ConvertOptions& o, std::string& report) {
  if (o.to == "keep") {  // a change of format only: periodic and unclamped B-splines stay so
    for (std::size_t i = 0; i < in.curves.size(); ++i)
      report += fmt::format("curve {} ({}): kept\n", label(in.curves[i].name, i), kind_name(in.curves[i].source));
    return in;
  }
  DocumentOf<D> out;
  out.units = in.units;
  // Where each input curve went in the output, for the wires.
  std::vector<std::vector<std::size_t>> placed(in.curves.size());
  // Names in use, so that the pieces' names NAME.k and wires NAME stay unique.
  std::set<std::string> curve_names, wire_names;
  for (const auto& c : in.curves)
    if (!c.name.empty()) curve_names.insert(c.name);
  for (const auto& w : in.wires)
    if (!w.name.empty()) wire_names.insert(w.name);
  for (std::size_t i = 0; i < in.curves.size(); ++i) {
    const auto& c = in.curves[i];
    const std::string who = "curve " + label(c.name, i) + " (" + kind_name(c.source) + ")";
    auto check_error = [&](double error, const std::string& warning) {
      if (!warning.empty()) std::cerr << "castel: warning: " << who << ": " << warning << "\n";
      if (o.tol >= 0 && error > o.tol)
        throw Error(who + ": its conversion moves it by " + fmt_number(error) + ", more than --tol " +
                    fmt_number(o.tol) + "; give --tol " + fmt_number(error) + " or more, or leave --tol out");
    };
    if (o.to == "bspline") {
      auto converted = as_bspline<D>(c.curve);
      check_error(converted.error, converted.warning);
      int removed = 0;
      if (o.tol > converted.error) removed = remove_knots_within(converted.curve, o.tol - converted.error);
      const auto& s = converted.curve;
      report += fmt::format("{}: bspline of degree {}, {} poles{}{}{}\n", who, s.degree(), s.pole_count(),
                            s.is_rational() ? ", rational" : "",
                            removed > 0 ? fmt::format(", {} knots removed", removed) : "",
                            converted.error > 0 ? ", error " + fmt_number(converted.error) : "");
      placed[i].push_back(out.curves.size());
      out.curves.emplace_back(c.name, source_of(s));
      continue;
    }
    const auto converted = as_bezier_pieces<D>(c.curve);
    check_error(converted.error, converted.warning);
    const std::string base = label(c.name, i);
    for (std::size_t k = 0; k < converted.pieces.size(); ++k) {
      const auto& piece = converted.pieces[k].curve;
      std::string name = c.name;
      if (converted.pieces.size() > 1) {
        name = base + "." + std::to_string(k);
        if (!curve_names.insert(name).second)
          throw Error(who + ": its piece " + std::to_string(k) + " would be named " + name +
                      ", which another curve has; rename one of them");
      }
      placed[i].push_back(out.curves.size());
      out.curves.emplace_back(name, BezierSource<D>{piece.poles(), piece.weights()});
    }
    if (converted.pieces.size() > 1) {
      if (!wire_names.insert(base).second)
        throw Error(who + ": the wire of its pieces would be named " + base +
                    ", which another wire has; rename one of them");
      Wire w{base, {}, {}, std::nullopt};  // closed when the curve's ends meet
      for (std::size_t index : placed[i]) w.curves.emplace_back(index);
      out.wires.push_back(std::move(w));
    }
    report += fmt::format("{}: {} bezier piece{}\n", who, converted.pieces.size(),
                          converted.pieces.size() == 1 ? "" : "s");
  }
  // Wires of the input name the converted curves by index: a curve cut into pieces
  // contributes all its pieces in order, or in reverse order, each reversed, where the
  // wire runs the curve reversed.
  const auto chains = in.resolve_wires();
  for (std::size_t w = 0; w < chains.size(); ++w) {
    Wire wire{in.wires[w].name, {}, {}, in.wires[w].closed};
    for (std::size_t j = 0; j < chains[w].size(); ++j) {
      const auto& pieces = placed[chains[w][j]];
      const bool reversed = !in.wires[w].reversed.empty() && in.wires[w].reversed[j];
      for (std::size_t k = 0; k < pieces.size(); ++k) {
        wire.curves.emplace_back(reversed ? pieces[pieces.size() - 1 - k] : pieces[k]);
        wire.reversed.push_back(reversed);
      }
    }
    if (std::find(wire.reversed.begin(), wire.reversed.end(), true) == wire.reversed.end()) wire.reversed.clear();
    out.wires.push_back(std::move(wire));
  }
  return out;
}

}  // namespace

Action add_convert(CLI::App& app) {
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand(
      "convert", "Write every curve in its canonical form: one B-spline each, or Bezier pieces");
  sub->footer(
      "Examples:\n"
      "  castel convert part.stp part.json             # one B-spline per edge, wires kept\n"
      "  castel convert profile.json out.igs --to bezier");
  sub->add_option("IN", o->input, "curve document (.json), STEP, IGES or BREP file")->required();
  sub->add_option("OUT", o->output,
                  "output curve document (.json; '-' for standard output) or STEP, IGES, BREP file")
      ->required();
  add_input_options(*sub, o->input_options);
  auto* to = sub->add_option("--to", o->to,
                             "keep (each curve as it is: the default when IN or OUT is a STEP, IGES or BREP "
                             "file), bspline (the default between curve documents) or bezier")
                 ->check(CLI::IsMember({"keep", "bspline", "bezier"}));
  sub->add_option("--tol", o->tol,
                  "allowed change of each curve in model units: inexact conversions must stay within "
                  "it, and B-spline knots that can go within it are removed (default: exact only)")
      ->check(positive_number("--tol 1e-6", true));
  auto* tol = sub->get_option("--tol");
  return [o, to, tol]() {
    if (to->count() == 0) o->to = is_occt_file(o->input) || is_occt_file(o->output) ? "keep" : "bspline";
    if (o->to == "keep" && tol->count() > 0) throw Error("--tol needs --to bspline or --to bezier; add one, or leave --tol out");
    require_document_output(o->output, "convert", true);
    const Document in = read_input(o->input, o->input_options);
    std::string report;
    const Document out = std::visit([&](const auto& d) -> Document { return convert(d, *o, report); }, in);
    write_document_output(o->output, out);
    (o->output == "-" ? std::cerr : std::cout) << report;
    return 0;
  };
}

}  // namespace castel::cli
