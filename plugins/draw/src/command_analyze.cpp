// castel_analyze shape_or_curve [-tol X] [-preset occt|class-a] [-worst N]: the continuity
// at every wire joint, interior knot and seam, worst first, as `castel analyze` prints it.
#include <fmt/format.h>

#include <cstring>
#include <optional>
#include <string>

#include "commands.hpp"
#include "continuity_table.hpp"
#include "document_continuity.hpp"
#include "draw_arguments.hpp"
#include "draw_document.hpp"

namespace castel::draw {

namespace {

constexpr const char* usage = "castel_analyze shape_or_curve [-tol X] [-preset occt|class-a] [-worst N]";

int analyze(Draw_Interpretor& di, Standard_Integer argc, const char** argv) {
  return run_command(di, "castel_analyze", usage, [&] {
    if (argc < 2) throw UsageError("give a DRAW curve or shape");
    // The presets of `castel analyze` (README, "Tolerances"): occt is LocalAnalysis's defaults.
    ContinuityTolerances tol;
    std::optional<double> position;
    std::optional<std::size_t> worst;
    for (int i = 2; i < argc; ++i) {
      const std::string option = argv[i];
      if (i + 1 >= argc) throw UsageError(option + ": a value must follow it");
      const char* value = argv[++i];
      if (option == "-tol") {
        position = parse_positive("-tol", value);
      } else if (option == "-preset") {
        if (std::strcmp(value, "class-a") == 0) {
          tol.angle_deg = 0.01;
          tol.curvature = 0.005;
          tol.derivative = 1e-4;
        } else if (std::strcmp(value, "occt") != 0) {
          throw UsageError(std::string("-preset = '") + value + "' must be occt or class-a");
        }
      } else if (option == "-worst") {
        const double n = parse_number("-worst", value);
        if (n < 0 || n != static_cast<double>(static_cast<long>(n))) throw UsageError("-worst must be a count >= 0");
        worst = static_cast<std::size_t>(n);
      } else {
        throw UsageError("unknown option '" + option + "'");
      }
    }
    if (position) tol.position = *position;
    const DrawDocument d = draw_document(argv[1]);
    const cli::DocumentContinuity a = cli::document_continuity(d.document, tol);
    std::string text = fmt::format("{}: {}\n", argv[1], d.what);
    for (const auto& note : d.notes) text += "  note: " + note + "\n";
    text += continuity_table(argv[1], a, tol, d.document.units, worst);
    text += worst_place_line(a);
    print(di, text);
    return 0;
  });
}

}  // namespace

void add_analyze(Draw_Interpretor& di) {
  di.Add("castel_analyze",
         "castel_analyze shape_or_curve [-tol X] [-preset occt|class-a] [-worst N]\n"
         "\t\tcontinuity (C0..C3, G0..G3, measured) at every wire joint, interior knot and seam of a\n"
         "\t\tcurve or of a shape's edges and wires, worst first, as `castel analyze` prints it;\n"
         "\t\t-tol: gap tolerance in model units (0.001); -preset occt (LocalAnalysis's defaults:\n"
         "\t\t0.0573 deg, 1%) or class-a (0.01 deg, 0.5%); -worst N: the N worst places only.\n"
         "\t\tA shape's curves are named e1, e2, ... as `explode shape e` numbers its edges.",
         __FILE__, analyze, command_group);
}

}  // namespace castel::draw
