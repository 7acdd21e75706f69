// Curve documents written as STEP, IGES and OCCT BREP files, every real exactly.
//
// OCCT's writers print 12 (STEP) and 9 (IGES) significant digits; castel sets their
// FloatWriter so that every pole, weight and knot reads back bit for bit, keeping each
// format's syntax (a STEP real keeps its decimal point; IGES keeps its 72-column lines).
#pragma once

#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

#include "castel/document.hpp"

namespace castel::occt {

/// One edge per curve and one TopoDS_Wire per document wire (its curves oriented as the
/// wire runs them), in a compound. 2D curves lie in the plane z = 0.
TopoDS_Shape to_occt_shape(const Document& doc);

/// By the extension (file_format): STEP as a geometric curve set (wires as composite curves),
/// IGES with an entity 126 per curve (wires as composite curves, 102), BREP as to_occt_shape
/// makes it. The document's unit becomes the file's. STEP and IGES hold each curve once:
/// a wire that would use a curve a second time (one an earlier wire holds, or the same curve
/// twice) is not written, and the returned notes say so. Throws castel::Error naming the
/// file and the curve at fault (degree above 25, an interior break, a real OCCT cannot
/// print exactly, a file that cannot be written).
std::vector<std::string> write_file(const std::string& path, const Document& doc);

}  // namespace castel::occt
