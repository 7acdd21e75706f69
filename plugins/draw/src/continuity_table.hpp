// The joint table of `castel analyze` (its text format, plugins/cli/src/continuity_text.hpp)
// for what DRAW analysed, and a one-line summary of its worst place.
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
