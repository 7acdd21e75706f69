// castel info FILE... [--raw]: what each file holds, curve by curve.
#include <fmt/format.h>

#include <string>
#include <vector>

#include "castel/document.hpp"
#include "castel/format.hpp"
#include "commands.hpp"
#include "input.hpp"
#include "input_options.hpp"
#if CASTEL_CLI_WITH_OCCT
#include <algorithm>
#include <map>

#include "model_input.hpp"
#endif

namespace castel::cli {

namespace {

template <int D>
std::string describe(const CanonicalCurve<D>& curve) {
  return std::visit(
      [](const auto& c) -> std::string {
        using C = std::decay_t<decltype(c)>;
        const Domain d = c.domain();
        const std::string dom = fmt::format("[{}, {}]", d.first, d.last);
        if constexpr (std::is_same_v<C, Bezier<D>>) {
          return fmt::format("{}Bezier of degree {}, domain {}", c.is_rational() ? "rational " : "",
                             c.degree(), dom);
        } else if constexpr (std::is_same_v<C, BSpline<D>>) {
          const std::size_t interior = c.interior_knots().size();
          return fmt::format("{}{}B-spline of degree {}, {} poles, {} knots ({} interior value{}), domain {}",
                             c.is_periodic() ? "periodic " : "", c.is_rational() ? "rational " : "",
                             c.degree(), c.pole_count(), c.knots().size(), interior,
                             interior == 1 ? "" : "s", dom);
        } else {
          return fmt::format("barycentric Lagrange interpolant of degree {}, domain {}", c.degree(), dom);
        }
      },
      curve);
}

template <int D>
std::string info(const std::string& file, const DocumentOf<D>& doc) {
  std::string out = fmt::format("{}: {}D, units {}, {} curve{}, {} wire{}\n", file, D, doc.units,
                                doc.curves.size(), doc.curves.size() == 1 ? "" : "s", doc.wires.size(),
                                doc.wires.size() == 1 ? "" : "s");
  for (std::size_t i = 0; i < doc.curves.size(); ++i) {
    const auto& c = doc.curves[i];
    out += fmt::format("  [{}] {:<12} {:<16} {}\n", i, c.name.empty() ? "-" : c.name, kind_name(c.source),
                       describe<D>(c.curve));
  }
  const auto chains = doc.resolve_wires();
  for (std::size_t w = 0; w < chains.size(); ++w) {
    out += fmt::format("  wire {}:", doc.wires[w].name.empty() ? std::to_string(w) : doc.wires[w].name);
    for (std::size_t i : chains[w]) out += fmt::format(" {}", doc.curves[i].name.empty() ? std::to_string(i) : doc.curves[i].name);
    out += "\n";
  }
  return out;
}

#if CASTEL_CLI_WITH_OCCT
const char* format_name(occt::FileFormat f) {
  return f == occt::FileFormat::step ? "STEP" : f == occt::FileFormat::iges ? "IGES" : "BREP";
}

// A STEP, IGES or BREP file: the counts OCCT's exploration gives, the curves by kind, then
// every curve, skipped edge, wire and message.
std::string info(const occt::Model& m) {
  std::size_t closed = 0;
  for (const auto& w : m.wires) closed += w.closed;
  std::string out = fmt::format("{}: {}, 3D, units {}, {} faces, {} edges: {} curves, {} skipped; {} wire{} ({} closed)\n",
                                m.file, format_name(m.format), m.units, m.faces, m.edges, m.curves.size(),
                                m.skipped.size(), m.wires.size(), m.wires.size() == 1 ? "" : "s", closed);
  struct Kind {
    std::size_t count = 0, rational = 0, periodic = 0, approximated = 0;
    int min_degree = 1 << 30, max_degree = 0;
  };
  std::map<std::string, Kind> kinds;
  for (const auto& c : m.curves) {
    Kind& k = kinds[c.source];
    ++k.count;
    k.rational += c.curve.is_rational();
    k.periodic += c.curve.is_periodic();
    k.approximated += !c.exact;
    k.min_degree = std::min(k.min_degree, c.curve.degree());
    k.max_degree = std::max(k.max_degree, c.curve.degree());
  }
  for (const auto& [source, k] : kinds) {
    const std::string degrees = k.min_degree == k.max_degree ? std::to_string(k.min_degree)
                                                             : fmt::format("{}..{}", k.min_degree, k.max_degree);
    out += fmt::format("  {:>6} {:<24} as B-splines of degree {}, {} rational, {} periodic{}\n", k.count, source,
                       degrees, k.rational, k.periodic,
                       k.approximated > 0 ? fmt::format(", {} approximated", k.approximated) : "");
  }
  for (std::size_t i = 0; i < m.curves.size(); ++i) {
    const auto& c = m.curves[i];
    out += fmt::format("  [{}] {:<12} edge {:<5} {:<18} {}{}{}\n", i, c.name.empty() ? "-" : c.name, c.edge, c.source,
                       describe<3>(CanonicalCurve<3>(c.curve)), c.free ? ", free" : "",
                       c.exact ? "" : ", approximated within " + fmt_number(c.error));
  }
  for (const auto& s : m.skipped) out += fmt::format("  edge {}: no curve: {}\n", s.edge, s.reason);
  for (std::size_t w = 0; w < m.wires.size(); ++w) {
    const auto& wire = m.wires[w];
    out += fmt::format("  wire {}{}{}:", wire.name.empty() ? std::to_string(w) : wire.name,
                       wire.face > 0 ? fmt::format(" (face {})", wire.face) : " (free)", wire.closed ? " closed" : "");
    for (std::size_t i = 0; i < wire.curves.size(); ++i)
      out += fmt::format(" {}{}", wire.curves[i], wire.reversed[i] ? "r" : "");
    out += "\n";
  }
  for (const auto& line : m.warnings) out += "  " + line + "\n";
  return out;
}
#endif

}  // namespace

Action add_info(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto options = std::make_shared<InputOptions>();
  CLI::App* sub = app.add_subcommand("info", "Describe the curves and wires of each file");
  sub->footer(
      "Examples:\n"
      "  castel info data/samples/carbody.json\n"
      "  castel info part.stp            # curves by OCCT type, every curve, wires, unit, OCCT's messages");
  sub->add_option("FILE", *files, "curve documents (.json), STEP, IGES or BREP files")->required();
  add_input_options(*sub, *options);
  return [files, options]() {
    std::string out;
    for (const auto& f : *files) {
#if CASTEL_CLI_WITH_OCCT
      if (is_occt_file(f)) {
        out += info(read_model_input(f, *options));
        continue;
      }
#endif
      const Document doc = read_input(f, *options);
      out += std::visit([&](const auto& d) { return info(f, d); }, doc);
    }
    write_output("", out);
    return 0;
  };
}

}  // namespace castel::cli
