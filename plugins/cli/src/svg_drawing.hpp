// Polylines drawn as one self-contained SVG: what `castel tessellate --format svg` writes and
// the HTML report embeds. Model coordinates go in unchanged (y up), the viewBox fits the
// drawing with a margin, and strokes and marks keep their size on the page whatever the
// model's size. 3D points reach the page through a chosen view.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "castel/vec.hpp"

namespace castel::cli {

/// Text for XML and HTML: & < > " escaped.
std::string xml_escaped(const std::string& text);

/// xy: the model seen from +z (x right, y up: the top); xz: from -y (x right, z up: the
/// front); yz: from +x (y right, z up: the side); iso: from (1, -1, 1), the corner those three
/// see, z up: x points right and down, y right and up, z up. That is OCCT's V3d_XposYnegZpos,
/// its default axonometric view (V3d_TypeOfOrientation_Zup_AxoRight), a rotation (no mirror).
enum class View { xy, xz, yz, iso };

/// "xy", "xz", "yz" or "iso"; anything else is a castel::Error naming --view.
View parse_view(const std::string& name);
const char* view_name(View view);

/// A point on the drawing's plane, in model units, y up.
struct PagePoint {
  double x = 0, y = 0;
};

PagePoint project(const Vec<3>& p, View view);
PagePoint project(const Vec<2>& p, View view);  ///< a planar point is drawn as it is: xy only

/// The view that shows 3D points without loss when they lie in a plane z, y or x = constant
/// (within 1e-12 of their extent), in that order; iso otherwise.
View fitting_view(const std::vector<Vec<3>>& points);

struct DrawnPolyline {
  std::string title;  ///< shown when the pointer rests on it
  std::vector<PagePoint> points;
  std::string style = "curve";  ///< its CSS class: curve, wire, or one of SvgOptions::css
};

struct DrawnMark {
  PagePoint at;
  std::string title;
  std::string style = "vertex";  ///< vertex, forced, gap, or one of SvgOptions::css
  double size = 1;               ///< its radius in units of SvgOptions::mark_px
};

/// Many straight segments as one path (a curvature comb's teeth), drawn under the polylines.
struct DrawnSegments {
  std::string style;  ///< its CSS class, one of SvgOptions::css
  std::vector<std::array<PagePoint, 2>> segments;
};

/// A short text beside a point (up and to the right of it, clear of a mark there).
struct DrawnLabel {
  PagePoint at;
  std::string text;
  std::string style = "label";  ///< label, or one of SvgOptions::css
};

struct Drawing {
  std::string title;
  std::vector<DrawnSegments> segments;
  std::vector<DrawnPolyline> polylines;
  std::vector<DrawnMark> marks;    ///< dots drawn over the polylines
  std::vector<DrawnLabel> labels;  ///< drawn last, with a white halo
};

struct SvgOptions {
  double max_width_px = 960;   ///< the page fits in max_width_px x max_height_px, aspect kept
  double max_height_px = 720;
  double margin = 0.04;        ///< around the drawing, as a fraction of its larger extent
  double stroke_px = 1.25;     ///< line width on the page
  double mark_px = 2.5;        ///< a mark's radius on the page
  double label_px = 11;        ///< a label's font size on the page
  std::string css;             ///< more rules for the style sheet
  /// With its xmlns, so that it stands alone as a .svg file; inline in HTML it needs none
  /// (and the page then names no URL at all).
  bool standalone = true;
};

/// One <svg> element (with its xmlns when standalone, so that it stands alone as a .svg file):
/// an embedded style sheet, no external reference, no script. Strokes use
/// vector-effect="non-scaling-stroke"; marks' radii and labels' font size are converted to
/// model units from the page's scale. An empty drawing gives an empty 1 x 1 page.
std::string svg_drawing(const Drawing& drawing, const SvgOptions& options = {});

}  // namespace castel::cli
