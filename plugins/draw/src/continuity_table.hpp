// The joint table of `castel analyze` (its text format, plugins/cli/src/command_analyze.cpp):
// a summary line, the tolerances, one line per place worst first with its measured values,
// then one line per wire. The CLI keeps its formatting private, so it is written again here
// in the same columns; sharing it (a continuity_text.cpp in plugins/cli) would keep the two
// from drifting.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "castel/joint_continuity.hpp"
#include "document_continuity.hpp"

namespace castel::draw {

/// `title` names what was analysed (a DRAW variable); `units` the positions' unit.
/// `worst`: only the N worst places and wires.
std::string continuity_table(const std::string& title, const cli::DocumentContinuity& a,
                             const ContinuityTolerances& tolerances, const std::string& units,
                             std::optional<std::size_t> worst);

/// One line: the worst place's G and C and where it is, or that there is no place.
std::string worst_place_line(const cli::DocumentContinuity& a);

}  // namespace castel::draw
