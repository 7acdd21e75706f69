// The HTML report of `castel analyze --html OUT`: one self-contained page (inline SVG from
// svg_drawing.hpp and an inline style sheet; no script is needed, none is fetched) that shows
// what analyze measured. Per file: a summary, the tolerances, an overview drawing, then one
// panel per wire and per curve in no wire, each drawn at its own scale with its curvature
// combs (curvature_comb.hpp) and its places coloured by the G they reach; last, the table of
// every place, worst first, whose numbers label the marks. 3D panels can be turned between
// front, side, top and iso views (radio buttons and CSS, so they work without JS too).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "castel/document.hpp"
#include "castel/joint_continuity.hpp"
#include "document_continuity.hpp"

namespace castel::cli {

/// One file as analyze measured it.
struct AnalysedFile {
  std::string file;  ///< as given on the command line
  Document document;
  ContinuityTolerances tolerances;  ///< position in the document's own unit
  DocumentContinuity continuity;    ///< document_continuity(document, tolerances)
};

struct HtmlReportOptions {
  std::string title = "castel analyze";
  std::string preset;               ///< the tolerances' preset, shown beside them ("" for none)
  double drawing_width_px = 1240;   ///< every drawing fits in this width
  double panel_height_px = 480;     ///< and in this height (a wire's or a curve's panel)
  double overview_height_px = 560;  ///< a file's overview
  /// Panels drawn per file at most: the wires and curves with the worst places (the page of
  /// a file with hundreds of wires stays a few MB); the others are in the overview and the table.
  std::size_t max_panels = 30;
  /// Teeth per curve, about: each knot span gets its share, at least 4 and at most 64.
  int comb_teeth_per_curve = 96;
};

/// The page. Tessellation (tessellation.hpp) at 2.5e-4 of each drawing's size (the diagonal
/// of its curves' poles' box): a quarter of a pixel when that size spans the drawing. Combs
/// at one scale per panel, comb_scale's 95th-percentile tooth a tenth of its size, teeth
/// clipped at 1.5 times that (drawn orange). Throws castel::Error naming the file and the
/// curve when a curve cannot be tessellated or combed.
std::string html_report(const std::vector<AnalysedFile>& files,
                        const HtmlReportOptions& options = {});

}  // namespace castel::cli
