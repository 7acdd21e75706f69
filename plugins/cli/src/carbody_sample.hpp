// The bundled car-body sample (data/samples/README.md): car-body style profiles in
// millimetres whose every joint and interior knot has a continuity known by construction,
// and the lecture's helix and tennis-ball seam fitted by approximate_function. Kernel only:
// `castel sample` writes it, tests/test_samples.cpp rebuilds it and compares.
#pragma once

#include "castel/document.hpp"

namespace castel::cli {

/// The sample document, bit for bit the same on every run: the side silhouette (a closed
/// wire of eight pieces in the plane y = 0), the front wheel arch and the shoulder line (open
/// 3D wires of three pieces), the helix and the tennis-ball seam (curves of their own).
DocumentOf<3> carbody_sample();

}  // namespace castel::cli
