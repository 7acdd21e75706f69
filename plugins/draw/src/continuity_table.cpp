#include "continuity_table.hpp"

#include <fmt/format.h>

#include "continuity_text.hpp"

namespace castel::draw {

std::string continuity_table(const std::string& title, const cli::DocumentContinuity& a,
                             const ContinuityTolerances& tol, const std::string& units,
                             std::optional<std::size_t> worst) {
  const std::string tolerance_line =
      fmt::format("  tolerances: position {:.3g} {}, angle {:.3g} deg, curvature {:.3g}%, derivatives {:.3g}\n",
                  tol.position, units, tol.angle_deg, 100 * tol.curvature, tol.derivative);
  return cli::continuity_text(title, a, tolerance_line, worst);
}

std::string worst_place_line(const cli::DocumentContinuity& a) {
  const auto worst = cli::worst_place(a, cli::places_worst_first(a));
  if (!worst) return "worst: none (no joint, interior knot or seam)\n";
  const cli::Place& p = a.places[*worst];
  return fmt::format("worst: {} {} {}{}{}\n", cli::level(p.joint.G, 'G'), cli::level(p.joint.C, 'C'),
                     cli::place_name(a, p), p.joint.reason.empty() ? "" : ": ", p.joint.reason);
}

}  // namespace castel::draw
