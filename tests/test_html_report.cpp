// The HTML report of castel analyze (plugins/cli/src/html_report.hpp) on the car-body sample
// (data/samples/README.md): a well-formed page, one <svg> per view, every joint by its name,
// the table worst first, nothing outside the page; the drawing module's additions
// (svg_drawing.hpp); and, where Chromium is installed, a headless screenshot of the page.
#include <sys/wait.h>

#include <array>
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "castel/error.hpp"
#include "castel/json/document_json.hpp"
#include "document_continuity.hpp"
#include "html_report.hpp"
#include "svg_drawing.hpp"

using namespace castel;
using namespace castel::cli;

namespace {

const std::string sample = std::string(CASTEL_SOURCE_DIR) + "/data/samples/carbody.json";

AnalysedFile analysed_sample() {
  const Document doc = json::read_document_file(sample);
  const ContinuityTolerances tol;  // analyze's occt preset; the sample is in millimetres
  const DocumentContinuity a = document_continuity(std::get<DocumentOf<3>>(doc), tol);
  return {"carbody.json", doc, tol, a};
}

const std::string& sample_page() {
  static const std::string page =
      html_report({analysed_sample()}, {.title = "castel analyze", .preset = "occt"});
  return page;
}

std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = 0; (at = text.find(what, at)) != std::string::npos; at += what.size()) ++n;
  return n;
}

// Every element closed in order, XML style (void elements written <x/>); the contents of
// <style> are text. Returns "" when balanced, else what is wrong and where.
std::string unbalanced(const std::string& page) {
  std::vector<std::string> open;
  std::size_t at = 0;
  while ((at = page.find('<', at)) != std::string::npos) {
    const std::size_t end = page.find('>', at);
    if (end == std::string::npos) return "a tag not closed at " + std::to_string(at);
    const std::string tag = page.substr(at + 1, end - at - 1);
    at = end + 1;
    if (tag.rfind("!DOCTYPE", 0) == 0) continue;
    if (tag.empty()) return "an empty tag at " + std::to_string(end);
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name)
        return "</" + name + "> at " + std::to_string(end) + " closes " +
               (open.empty() ? "nothing" : "<" + open.back() + ">");
      open.pop_back();
      continue;
    }
    if (tag.back() == '/') continue;
    const std::string name = tag.substr(0, tag.find_first_of(" \n"));
    open.push_back(name);
    if (name == "style") {  // its text may not be markup: skip to its end tag
      at = page.find("</style>", at);
      if (at == std::string::npos) return "<style> not closed";
    }
  }
  return open.empty() ? std::string() : "<" + open.back() + "> not closed";
}

}  // namespace

BOOST_AUTO_TEST_CASE(page_is_well_formed) {
  const std::string& page = sample_page();
  BOOST_TEST(page.rfind("<!DOCTYPE html>\n<html", 0) == 0u);
  BOOST_TEST(unbalanced(page) == "");
  BOOST_TEST(page.find("<title>castel analyze: carbody.json</title>") != std::string::npos);
  BOOST_TEST(page.find("<h2>carbody.json</h2>") != std::string::npos);
  // The checker itself: a mismatch is found.
  BOOST_TEST(unbalanced("<p><b></p></b>") != "");
  BOOST_TEST(unbalanced("<div><p>x</p>") == "<div> not closed");
}

BOOST_AUTO_TEST_CASE(page_refers_to_nothing_outside) {
  const std::string& page = sample_page();
  for (const char* banned :
       {"http", "src=", "href=", "@import", "url(", "<script", "<link", "<image", "<use"})
    BOOST_TEST(page.find(banned) == std::string::npos, banned);
}

BOOST_AUTO_TEST_CASE(one_svg_per_view) {
  const std::string& page = sample_page();
  // Five views (front, side, top, iso) for every panel that is not planar: the overview, the
  // wheel arch, the shoulder line, the helix and the seam; the silhouette lies in y = 0: one
  // view. Plus the legend's six symbols.
  BOOST_TEST(occurrences(page, "<div class=\"view view-") == 5u * 4u + 1u);
  BOOST_TEST(occurrences(page, "<svg ") == 5u * 4u + 1u + 6u);
  BOOST_TEST(occurrences(page, "<div class=\"view view-xz\">") == 6u);
  // Every view's div holds exactly one <svg>.
  for (std::size_t at = 0; (at = page.find("<div class=\"view view-", at)) != std::string::npos;
       ++at) {
    const std::size_t end = page.find("</div>", at);
    BOOST_TEST(occurrences(page.substr(at, end - at), "<svg ") == 1u);
  }
  // The default view, checked without JS: the overview, nearly flat, from the front (the car
  // is 4.5 m long and 1.4 m high, the shoulder line bulges 0.1 m); the helix (r = 10, 25 high,
  // panel 3 after the three wires) in iso.
  BOOST_TEST(page.find("id=\"f0-all-xz\" class=\"v-xz\" checked=\"checked\"") != std::string::npos);
  BOOST_TEST(page.find("id=\"f0-p3-iso\" class=\"v-iso\" checked=\"checked\"") !=
             std::string::npos);
  BOOST_TEST(occurrences(page, "checked=\"checked\"") == 5u);
}

BOOST_AUTO_TEST_CASE(every_joint_by_name_worst_first) {
  const AnalysedFile f = analysed_sample();
  const std::string& page = sample_page();
  std::size_t joints = 0;
  for (const auto& p : f.continuity.places)
    if (p.kind == "joint") {
      ++joints;
      const std::string name =
          f.continuity.names[p.curves[0]] + " \u2192 " + f.continuity.names[p.curves[1]];
      BOOST_TEST(page.find("<td class=\"name\">" + name + "</td>") != std::string::npos, name);
    }
  BOOST_TEST(joints ==
             12u);  // README: 8 in the closed silhouette, 2 in the arch, 2 in the shoulder line
  // README's table: the worst is the boot lid's edge (a 68.87 degree corner), then the cowl
  // (30.57).
  BOOST_TEST(page.find("<tr class=\"lv0\"><td>1</td><td class=\"g\">G0</td><td>C0</td><td "
                       "class=\"text\">joint</td>"
                       "<td class=\"name\">boot_lid \u2192 tail</td>") != std::string::npos);
  BOOST_TEST(page.find("<tr class=\"lv0\"><td>2</td><td class=\"g\">G0</td><td>C0</td><td "
                       "class=\"text\">joint</td>"
                       "<td class=\"name\">bonnet \u2192 windscreen</td>") != std::string::npos);
  BOOST_TEST(page.find("<tr class=\"lv0\"><td>3</td><td class=\"g\">G0</td><td>C0</td><td "
                       "class=\"text\">seam</td>"
                       "<td class=\"name\">tennis_ball_seam seam</td>") != std::string::npos);
  // Every place has its row and its marks: one per view it is drawn in.
  BOOST_TEST(occurrences(page, "<tr class=\"lv") == f.continuity.places.size());
  // README: the roof's two knots, roof > rear_window, nose > bonnet, arch_front > arch_crown, the
  // crown's knot, shoulder_front > shoulder_mid and the shoulder's knot 0.3.
  BOOST_TEST(occurrences(page, "<td class=\"g\">G3</td>") == 8u);
  BOOST_TEST(page.find("Tolerances (occt): position 0.001 mm, angle 0.0573&#176;, curvature 1%") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(panels_beyond_the_limit_are_left_out_worst_kept) {
  HtmlReportOptions o;
  o.max_panels = 2;
  const std::string page = html_report({analysed_sample()}, o);
  // The two panels with the worst places: the silhouette (#1, the boot lid's corner) and the
  // tennis-ball seam (#3, its seam); the arch, the shoulder line and the helix are left out.
  BOOST_TEST(page.find("<h3>wire side_silhouette</h3>") != std::string::npos);
  BOOST_TEST(page.find("<h3>curve tennis_ball_seam</h3>") != std::string::npos);
  for (const char* gone :
       {"<h3>wire front_wheel_arch</h3>", "<h3>wire shoulder_line</h3>", "<h3>curve helix</h3>"})
    BOOST_TEST(page.find(gone) == std::string::npos, gone);
  BOOST_TEST(page.find("3 more wires and curves") != std::string::npos);
  BOOST_TEST(occurrences(page, "<div class=\"view view-") ==
             4u + 1u + 4u);  // overview, silhouette, seam
  BOOST_TEST(unbalanced(page) == "");
}

BOOST_AUTO_TEST_CASE(planar_document_in_its_plane) {
  // The lecture's profile (data/samples/lecture.json): 2D, one closed wire of 5 curves and a
  // curve of its own; each drawing has the one view xy, and no buttons.
  const Document doc =
      json::read_document_file(std::string(CASTEL_SOURCE_DIR) + "/data/samples/lecture.json");
  const ContinuityTolerances tol;
  const DocumentContinuity a = document_continuity(std::get<DocumentOf<2>>(doc), tol);
  const std::string page = html_report({{"lecture.json", doc, tol, a}});
  BOOST_TEST(unbalanced(page) == "");
  BOOST_TEST(occurrences(page, "<div class=\"view view-xy\">") == 3u);  // overview, wire, shoulder
  BOOST_TEST(occurrences(page, "<svg ") == 3u + 6u);
  BOOST_TEST(page.find("<input") == std::string::npos);
  BOOST_TEST(page.find("2D, in mm") != std::string::npos);
  BOOST_TEST(occurrences(page, "<tr class=\"lv") == a.places.size());
}

BOOST_AUTO_TEST_CASE(svg_drawing_inline_labels_and_segments) {
  Drawing d;
  d.polylines.push_back({"a", {{0, 0}, {100, 0}}, "curve"});
  d.segments.push_back(
      {"tooth", {{PagePoint{0, 0}, PagePoint{0, 10}}, {PagePoint{50, 0}, PagePoint{50, 20}}}});
  d.labels.push_back({{100, 0}, "#1 <a&b>", "label"});
  d.marks.push_back({{100, 0}, "", "vertex", 2});
  SvgOptions o;
  o.max_width_px = 200;
  o.max_height_px = 200;
  o.margin = 0;
  o.mark_px = 2;
  const std::string standalone = svg_drawing(d, o);
  BOOST_TEST(standalone.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" ", 0) == 0u);
  o.standalone = false;
  const std::string inline_svg = svg_drawing(d, o);
  BOOST_TEST(
      inline_svg.rfind("<svg width=\"200\" height=\"40\" viewBox=\"0 -20 100 20\">", 0) == 0u,
      inline_svg);
  BOOST_TEST(inline_svg.find("http") == std::string::npos);
  // y up: the teeth go to -10 and -20 on the page, in one path.
  BOOST_TEST(inline_svg.find("d=\"M0,0 L0,-10 M50,0 L50,-20\"") != std::string::npos, inline_svg);
  // 2 page pixels per model unit: a label of 11 px is 5.5 units, its halo 1.5; a mark of size 2 has
  // radius 2.
  BOOST_TEST(inline_svg.find("<g font-size=\"5.5\" stroke-width=\"1.5\">") != std::string::npos,
             inline_svg);
  BOOST_TEST(inline_svg.find("&lt;a&amp;b&gt;</text>") != std::string::npos);
  BOOST_TEST(inline_svg.find("r=\"2\"") != std::string::npos, inline_svg);
  BOOST_TEST(unbalanced(inline_svg) == "");
}

// The iso view is OCCT's default axonometric one, V3d_XposYnegZpos: the eye at (1, -1, 1), z
// up, x to the right and down, y to the right and up (away from the eye), each axis at 30
// degrees from the horizontal; the screen's right and up vectors are orthonormal and their
// cross product points at the eye, so the drawing is a rotation of the model, not a mirror.
// +x and +y go right as in the front (xz) and side (yz) views, +z up as in both.
BOOST_AUTO_TEST_CASE(iso_view_is_right_handed) {
  const double s2 = std::sqrt(2.0), s6 = std::sqrt(6.0);
  const PagePoint x = project(Vec<3>{{1, 0, 0}}, View::iso), y = project(Vec<3>{{0, 1, 0}}, View::iso),
                  z = project(Vec<3>{{0, 0, 1}}, View::iso), o = project(Vec<3>{{0, 0, 0}}, View::iso);
  const auto tol = boost::test_tools::tolerance(1e-15);
  BOOST_TEST(o.x == 0.0);
  BOOST_TEST(o.y == 0.0);
  BOOST_TEST(x.x == 1 / s2, tol);   // right
  BOOST_TEST(x.y == -1 / s6, tol);  // and down
  BOOST_TEST(y.x == 1 / s2, tol);   // right
  BOOST_TEST(y.y == 1 / s6, tol);   // and up
  BOOST_TEST(z.x == 0.0);
  BOOST_TEST(z.y == 2 / s6, tol);   // up
  BOOST_TEST(std::atan2(-x.y, x.x) * 180 / std::numbers::pi == 30.0, tol);
  // The screen's right (the page x of each axis) and up (the page y) as model vectors.
  const std::array<double, 3> right{x.x, y.x, z.x}, up{x.y, y.y, z.y};
  const std::array<double, 3> eye{right[1] * up[2] - right[2] * up[1], right[2] * up[0] - right[0] * up[2],
                                  right[0] * up[1] - right[1] * up[0]};
  BOOST_TEST(right[0] * up[0] + right[1] * up[1] + right[2] * up[2] == 0.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(right[0] * right[0] + right[1] * right[1] + right[2] * right[2] == 1.0, tol);
  BOOST_TEST(up[0] * up[0] + up[1] * up[1] + up[2] * up[2] == 1.0, tol);
  const double s3 = std::sqrt(3.0);
  BOOST_TEST(eye[0] == 1 / s3, tol);
  BOOST_TEST(eye[1] == -1 / s3, tol);
  BOOST_TEST(eye[2] == 1 / s3, tol);
  // The same directions as the other views: +x right in the front view, +y right in the side view.
  BOOST_TEST(project(Vec<3>{{1, 0, 0}}, View::xz).x > 0);
  BOOST_TEST(project(Vec<3>{{0, 1, 0}}, View::yz).x > 0);
  BOOST_TEST(project(Vec<3>{{0, 0, 1}}, View::xz).y > 0);
}

BOOST_AUTO_TEST_CASE(bad_curve_is_named) {
  AnalysedFile f = analysed_sample();
  auto& doc = std::get<DocumentOf<3>>(f.document);
  // Poles too far apart for a tolerance: the drawing's size is infinite.
  doc.curves[0].curve =
      Bezier<3>({Vec<3>{{0, 0, 0}}, Vec<3>{{1, 0, 0}}, Vec<3>{{1e300, 1e300, 0}}});
  BOOST_CHECK_EXCEPTION(html_report({f}), Error, [](const Error& e) {
    const std::string m = e.what();
    BOOST_TEST_MESSAGE(m);
    return m ==
           "carbody.json: curve bonnet: its poles are too far apart to draw (their box's diagonal "
           "overflows)";
  });
}

// Where Chromium is installed: the page renders to a screenshot that is not blank.
BOOST_AUTO_TEST_CASE(chromium_screenshot) {
  if (std::system("command -v chromium > /dev/null 2>&1") != 0) {
    BOOST_TEST_MESSAGE("chromium is not installed: the browser test is skipped");
    return;
  }
  char pattern[] = "/tmp/castel_html_report_XXXXXX";
  const char* dir = mkdtemp(pattern);
  BOOST_TEST_REQUIRE(dir != nullptr);
  const std::filesystem::path tmp(dir), html = tmp / "report.html", png = tmp / "report.png";
  std::ofstream(html) << sample_page();
  const std::string command =
      "chromium --headless --no-sandbox --disable-gpu --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" +
      (tmp / "profile").string() + " --screenshot=" + png.string() +
      " --window-size=1400,1000 file://" + html.string() + " > " + (tmp / "log").string() + " 2>&1";
  const int status = std::system(command.c_str());
  BOOST_TEST((WIFEXITED(status) && WEXITSTATUS(status) == 0), command);
  BOOST_TEST_REQUIRE(std::filesystem::exists(png));
  // 1400 x 1000 of drawings and text: a blank or failed page compresses to a few kB.
  const auto bytes = std::filesystem::file_size(png);
  BOOST_TEST(bytes > 40000u, bytes);
  std::ifstream in(png, std::ios::binary);
  char signature[8] = {};
  in.read(signature, 8);
  BOOST_TEST(std::string(signature + 1, 3) == "PNG");
  std::filesystem::remove_all(tmp);
}
