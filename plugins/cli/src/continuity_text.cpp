#include "continuity_text.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace castel::cli {

namespace {

// The measured columns first, so that they line up whatever the names; the place and the
// reason last. K rel is |K_out - K_in| / max |K|, the G2 criterion on the curvature vectors.
const char* const table_header = "  G    C    gap        angle deg  speed    k in       k out      K rel     place: reason\n";

std::string text_line(const DocumentContinuity& a, const Place& p) {
  const JointContinuity& j = p.joint;
  const auto k = [&](double x) { return j.curvature_measured ? fmt::format("{:.4g}", x) : std::string("-"); };
  return fmt::format("  {:<4} {:<4} {:<10.3g} {:<10.4g} {:<8} {:<10} {:<10} {:<9} {}{}{}\n", level(j.G, 'G'),
                     level(j.C, 'C'), j.gap, j.angle_deg, j.speed_ratio ? fmt::format("{:.4g}", *j.speed_ratio) : "-",
                     k(j.curvature_in), k(j.curvature_out), k(j.curvature_vector_rel), place_name(a, p),
                     j.reason.empty() ? "" : ": ", j.reason);
}

std::string wire_line(const DocumentContinuity& a, const WireContinuity& w) {
  const auto worst = worst_place(a, w.places);
  const ContinuityCounts c = counts(a, w.places);
  return fmt::format("  {:<4} wire {}: {}, {}; {}, {}, {}: {}{}\n",
                     worst ? level(a.places[*worst].joint.G, 'G') : std::string("-"), w.name,
                     w.closed ? "closed" : "open", plural(w.curves.size(), "curve"), plural(c.joints, "joint"),
                     plural(c.knots, "knot"), plural(c.seams, "seam"), c.levels(),
                     worst ? "; worst " + place_name(a, a.places[*worst], false) : std::string());
}

}  // namespace

std::string level(int g, char kind) { return g < 0 ? std::string("none") : fmt::format("{}{}", kind, g); }

std::string plural(std::size_t n, const char* what) { return fmt::format("{} {}{}", n, what, n == 1 ? "" : "s"); }

std::string place_name(const DocumentContinuity& a, const Place& p, bool with_wire) {
  if (p.kind == "joint")
    return fmt::format("joint {} -> {}{}", a.names[p.curves[0]], a.names[p.curves[1]],
                       with_wire ? " (wire " + a.wires[p.wire].name + ")" : std::string());
  if (p.kind == "knot") return fmt::format("knot {} t={:.6g} (m={})", a.names[p.curves[0]], p.t[0], p.multiplicity);
  return fmt::format("seam {}", a.names[p.curves[0]]);
}

void ContinuityCounts::add(const Place& p) {
  ++by_level[p.joint.G + 1];
  (p.kind == "joint" ? joints : p.kind == "knot" ? knots : seams) += 1;
}

std::string ContinuityCounts::levels() const {
  return fmt::format("G3 {}, G2 {}, G1 {}, G0 {}, gaps {}", by_level[4], by_level[3], by_level[2], by_level[1],
                     by_level[0]);
}

ContinuityCounts counts(const DocumentContinuity& a, const std::vector<std::size_t>& places) {
  ContinuityCounts c;
  for (std::size_t i : places) c.add(a.places[i]);
  return c;
}

std::optional<std::size_t> worst_place(const DocumentContinuity& a, const std::vector<std::size_t>& places) {
  if (places.empty()) return std::nullopt;
  return *std::min_element(places.begin(), places.end(),
                           [&](std::size_t x, std::size_t y) { return worse(a.places[x], a.places[y]); });
}

std::vector<std::size_t> places_worst_first(const DocumentContinuity& a) {
  std::vector<std::size_t> order(a.places.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return worse(a.places[x], a.places[y]); });
  return order;
}

std::vector<std::size_t> wires_worst_first(const DocumentContinuity& a) {
  std::vector<std::size_t> wires(a.wires.size());
  for (std::size_t i = 0; i < wires.size(); ++i) wires[i] = i;
  std::stable_sort(wires.begin(), wires.end(), [&](std::size_t x, std::size_t y) {
    const auto px = worst_place(a, a.wires[x].places), py = worst_place(a, a.wires[y].places);
    return px && (!py || worse(a.places[*px], a.places[*py]));
  });
  return wires;
}

std::string continuity_text(const std::string& title, const DocumentContinuity& a, const std::string& tolerance_line,
                            std::optional<std::size_t> worst) {
  const std::vector<std::size_t> order = places_worst_first(a), wires = wires_worst_first(a);
  const ContinuityCounts all = counts(a, order);
  std::string text = fmt::format("{}: {} ({}, {}, {}): {}\n", title, plural(order.size(), "place"),
                                 plural(all.joints, "joint"), plural(all.knots, "knot"), plural(all.seams, "seam"),
                                 all.levels());
  text += tolerance_line;
  const std::size_t shown = std::min(order.size(), worst.value_or(order.size()));
  if (shown > 0) text += table_header;
  for (std::size_t i = 0; i < shown; ++i) text += text_line(a, a.places[order[i]]);
  if (shown > 0 && shown < order.size()) text += fmt::format("  ... and {} better places\n", order.size() - shown);
  const std::size_t shown_wires = std::min(wires.size(), worst.value_or(wires.size()));
  if (shown_wires > 0) text += fmt::format("  {}, worst first:\n", plural(wires.size(), "wire"));
  for (std::size_t i = 0; i < shown_wires; ++i) text += wire_line(a, a.wires[wires[i]]);
  if (shown_wires > 0 && shown_wires < wires.size())
    text += fmt::format("  ... and {} better wires\n", wires.size() - shown_wires);
  return text;
}

}  // namespace castel::cli
