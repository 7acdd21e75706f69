// `castel analyze`'s text report of a document's continuity: a summary line, the tolerances,
// one line per place worst first with its measured values, then one line per wire worst
// first. Shared with the DRAW plugin's castel_analyze (plugins/draw), so that the two print
// the same table.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "document_continuity.hpp"

namespace castel::cli {

/// "G2", "C1", or "none" below 0.
std::string level(int g, char kind);

/// "1 curve", "3 curves".
std::string plural(std::size_t n, const char* what);

/// "joint a -> b (wire w)", "knot a t=0.5 (m=2)", "seam a".
std::string place_name(const DocumentContinuity& a, const Place& p, bool with_wire = true);

/// The places counted by kind and by the G they reach.
struct ContinuityCounts {
  std::size_t by_level[5] = {0, 0, 0, 0, 0};  // none (a gap), G0..G3
  std::size_t joints = 0, knots = 0, seams = 0;
  void add(const Place& p);
  std::string levels() const;  // "G3 1, G2 0, G1 0, G0 0, gaps 0"
};

ContinuityCounts counts(const DocumentContinuity& a, const std::vector<std::size_t>& places);

/// The worst of `places` (the first under `worse`), if any.
std::optional<std::size_t> worst_place(const DocumentContinuity& a, const std::vector<std::size_t>& places);

/// Every place's index, worst first (stable).
std::vector<std::size_t> places_worst_first(const DocumentContinuity& a);

/// Every wire's index by its worst place; a wire without any (one open curve without knots) last.
std::vector<std::size_t> wires_worst_first(const DocumentContinuity& a);

/// The report, `title` naming what was analysed and `tolerance_line` its tolerances (one
/// line, ending in a newline); `worst` lists only the N worst places and wires.
std::string continuity_text(const std::string& title, const DocumentContinuity& a, const std::string& tolerance_line,
                            std::optional<std::size_t> worst);

}  // namespace castel::cli
