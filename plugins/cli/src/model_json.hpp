// A read model as JSON, for the pipe from the child process that reads a STEP, IGES or BREP
// file (model_input.cpp) to the command that uses it. Numbers are written in nlohmann's
// shortest round-trip form, so every pole, weight and knot arrives bit for bit.
#pragma once

#include <nlohmann/json.hpp>

#include "castel/occt/model.hpp"

namespace castel::cli {

nlohmann::json model_json(const occt::Model& model);

/// The model back; the curves are validated again by BSpline's constructor. Anything that
/// is not what model_json writes is a castel::Error.
occt::Model model_from_json(const nlohmann::json& json);

}  // namespace castel::cli
