#include <boost/test/unit_test.hpp>

#include <BRepTools.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <IGESControl_Reader.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Wire.hxx>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "castel/document.hpp"
#include "castel/occt/bspline_conversion.hpp"
#include "castel/occt/file_writing.hpp"
#include "castel/occt/model.hpp"
#include "support.hpp"
#include "support_bspline.hpp"

// Curve documents written as STEP, IGES and BREP and read back with OCCT's own readers:
// every pole, weight and knot comes back bit for bit, wires come back as wires.

using namespace castel;
using castel::test::error_message;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_curve(const BSpline<3>& a, const BSpline<3>& b) {
  if (a.degree() != b.degree() || a.is_periodic() != b.is_periodic() ||
      a.knots().size() != b.knots().size() || a.poles().size() != b.poles().size() ||
      a.weights().size() != b.weights().size())
    return false;
  for (std::size_t i = 0; i < a.knots().size(); ++i)
    if (!same_bits(a.knots()[i], b.knots()[i])) return false;
  for (std::size_t i = 0; i < a.poles().size(); ++i)
    for (int j = 0; j < 3; ++j)
      if (!same_bits(a.poles()[i][j], b.poles()[i][j])) return false;
  for (std::size_t i = 0; i < a.weights().size(); ++i)
    if (!same_bits(a.weights()[i], b.weights()[i])) return false;
  return true;
}

std::string temp_path(const std::string& name) {
  std::string file = "castel_occt_writing_";
  file += name;
  return (std::filesystem::temp_directory_path() / file).string();
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TopoDS_Shape read_step(const std::string& path) {
  STEPControl_Reader reader;
  BOOST_REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
  reader.SetSystemLengthUnit(1.0);  // millimetres, the documents' unit: no scaling (needs the model)
  reader.TransferRoots();
  return reader.OneShape();
}

TopoDS_Shape read_iges(const std::string& path) {
  IGESControl_Reader reader;
  Interface_Static::SetIVal("read.iges.bspline.continuity", 0);  // keep the curves whole
  BOOST_REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
  reader.TransferRoots();
  return reader.OneShape();
}

TopoDS_Shape read_brep(const std::string& path) {
  TopoDS_Shape shape;
  BRep_Builder builder;
  BOOST_REQUIRE(BRepTools::Read(shape, path.c_str(), builder));
  return shape;
}

// Every unique edge's B-spline, as castel reads it.
std::vector<BSpline<3>> edge_curves(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  std::vector<BSpline<3>> out;
  for (Standard_Integer i = 1; i <= edges.Extent(); ++i) {
    Standard_Real first = 0, last = 0;
    Handle(Geom_Curve) c = BRep_Tool::Curve(TopoDS::Edge(edges(i)), first, last);
    while (auto t = Handle(Geom_TrimmedCurve)::DownCast(c)) c = t->BasisCurve();
    auto b = Handle(Geom_BSplineCurve)::DownCast(c);
    BOOST_REQUIRE(!b.IsNull());
    out.push_back(occt::from_occt(b));
  }
  return out;
}

template <int D>
BSpline<3> lifted(const BSpline<D>& c) {
  std::vector<Vec<3>> poles;
  for (const auto& p : c.poles()) {
    Vec<3> q{};
    for (int k = 0; k < D; ++k) q[k] = p[k];
    poles.push_back(q);
  }
  return BSpline<3>(c.degree(), c.knots(), poles, c.weights(), c.is_periodic());
}

template <int D>
BSpline<3> lifted(const Bezier<D>& c) {
  std::vector<double> knots(static_cast<std::size_t>(c.degree()) + 1, 0.0);
  knots.resize(2 * knots.size(), 1.0);
  return lifted(BSpline<D>(c.degree(), knots, c.poles(), c.weights()));
}

// Random B-splines (test::random_bspline) of one kind: clamped (0), unclamped (1) or
// periodic (2); interior knots of multiplicity 1 .. degree (OCCT holds no break), weights
// in [0.2, 5]. Decimal knots: a periodic curve's knots outside its period are then sums
// rounded, which OCCT's periodic form would not rebuild exactly; castel's files hold them.
template <int D>
BSplineSource<D> random_bspline(std::mt19937& rng, int degree, bool rational, int kind) {
  using Options = test::RandomBSpline;
  Options o;
  o.rational = rational;
  o.periodic = kind == 2;
  o.ends = kind == 1 ? Options::Ends::unclamped : Options::Ends::clamped;
  o.max_spans = 5;
  o.weights = {0.2, 5};
  const BSpline<D> c = test::random_bspline<D>(rng, degree, o);
  return {c.degree(), c.knots(), c.poles(), c.weights(), c.is_periodic()};
}

// A document of every degree 1..25 (clamped, unclamped, periodic; rational or not) and a
// few Beziers (test::random_scaled_bezier, whose weights are > 0), with the awkward reals
// 1/3, 0.1, 1e-300 and -5e-324 among the B-splines' poles.
template <int D>
DocumentOf<D> random_document(std::mt19937& rng) {
  DocumentOf<D> doc;
  std::uniform_int_distribution<int> kind(0, 2), coin(0, 1);
  for (int degree = 1; degree <= 25; ++degree) {
    auto s = random_bspline<D>(rng, degree, coin(rng) == 1, degree <= 3 ? degree - 1 : kind(rng));
    if (!s.periodic) {
      s.poles.front()[0] = 1.0 / 3;
      s.poles.back()[1] = 0.1;
      s.poles[s.poles.size() / 2][0] = degree % 2 ? 1e-300 : -5e-324;
    }
    doc.curves.emplace_back(std::string(1, 'b').append(std::to_string(degree)), s);
  }
  for (int degree : {1, 2, 7, 25}) {
    const Bezier<D> b = test::random_scaled_bezier<D>(rng, degree, degree % 2 == 0);
    doc.curves.emplace_back(std::string(1, 'z').append(std::to_string(degree)),
                            BezierSource<D>{b.poles(), b.weights()});
  }
  return doc;
}

template <int D>
std::vector<BSpline<3>> expected_curves(const DocumentOf<D>& doc) {
  std::vector<BSpline<3>> out;
  for (const auto& c : doc.curves) out.push_back(std::visit([](const auto& k) -> BSpline<3> {
      if constexpr (std::is_same_v<std::decay_t<decltype(k)>, Lagrange<D>>) throw Error("no Lagrange here");
      else return lifted(k); }, c.curve));
  return out;
}

// Which expected curves came back bit for bit among `read`.
std::vector<bool> found(const std::vector<BSpline<3>>& expected, const std::vector<BSpline<3>>& read) {
  std::vector<bool> out;
  for (const auto& e : expected) {
    bool any = false;
    for (const auto& r : read) any = any || same_curve(e, r);
    out.push_back(any);
  }
  return out;
}

// The text castel's writers print for x in [1e-99, 1e100): 17 significant digits.
std::string printed(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%#.17G", x);
  return text;
}

// Every pole, weight and knot of `c` that prints with 17 digits is in the file's text
// (knots outside the period of a periodic curve excepted: the files hold one period).
bool all_reals_in(const BSpline<3>& c, const std::string& text) {
  auto in = [&](double x) {
    const double a = std::fabs(x);
    return a < 1e-99 || a >= 1e100 || x == 0 || text.find(printed(x)) != std::string::npos;
  };
  for (const auto& p : c.poles())
    for (int k = 0; k < 3; ++k)
      if (!in(p[k])) return false;
  for (double w : c.weights())
    if (!in(w)) return false;
  const Domain d = c.domain();
  for (double u : c.knots())
    if (!in(u) && (!c.is_periodic() || (d.contains(u)))) return false;
  return true;
}

// Some read curve of the same degree passes within 1e-12 (relative) of c at 33 parameters.
bool same_shape_among(const BSpline<3>& c, const std::vector<BSpline<3>>& read) {
  const Domain d = c.domain();
  for (const auto& r : read) {
    if (r.degree() != c.degree() || !(r.domain().first == d.first && r.domain().last == d.last)) continue;
    bool near = true;
    for (int i = 0; i <= 32 && near; ++i) {
      const double t = i == 32 ? d.last : d.first + d.length() * i / 32;
      const auto a = c.evaluate(t), b = r.evaluate(t);
      for (int k = 0; k < 3; ++k) near = near && std::fabs(a[k] - b[k]) <= 1e-12 * (1 + std::fabs(a[k]));
    }
    if (near) return true;
  }
  return false;
}

bool clamped(const BSpline<3>& c) {
  const auto& u = c.knots();
  const std::size_t p = static_cast<std::size_t>(c.degree());
  return !c.is_periodic() && u[0] == u[p] && u[u.size() - 1] == u[u.size() - 1 - p];
}

// Written, then read back two ways: by castel's reader, every curve bit for bit in every
// format; by OCCT's own readers, the same shape everywhere, bit for bit except where OCCT
// re-forms a curve (it clamps every IGES curve to its range, Segment in
// IGESToBRep_BasicCurve::TransferBSplineCurve; castel writes a periodic curve in its unwrapped
// form, which OCCT reads as the unclamped curve it is), and STEP and IGES files hold
// castel's reals.
template <int D>
void check_round_trips(const DocumentOf<D>& doc, const std::string& stem) {
  const auto expected = expected_curves(doc);
  for (const std::string ext : {"brep", "stp", "igs"}) {
    const std::string path = temp_path(stem + "." + ext);
    occt::write_file(path, Document(doc));
    std::vector<BSpline<3>> castel_read;
    for (const auto& c : occt::read_model(path).curves) castel_read.push_back(c.curve);
    BOOST_TEST(castel_read.size() == expected.size(), ext);
    const auto by_castel = found(expected, castel_read);
    const TopoDS_Shape shape = ext == "brep" ? read_brep(path) : ext == "stp" ? read_step(path) : read_iges(path);
    const auto occt_read = edge_curves(shape);
    BOOST_TEST(occt_read.size() == expected.size(), ext);
    const auto by_occt = found(expected, occt_read);
    const std::string text = file_text(path);
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const auto& e = expected[i];
      BOOST_TEST(by_castel[i], ext << ": " << doc.curves[i].name << " comes back bit for bit");
      const bool re_formed = (ext == "igs" && !clamped(e)) || e.is_periodic();
      if (re_formed)
        BOOST_TEST(same_shape_among(e, occt_read), ext << ": " << doc.curves[i].name << " keeps its shape in OCCT");
      else
        BOOST_TEST(by_occt[i], ext << ": " << doc.curves[i].name << " comes back bit for bit in OCCT");
      if (ext != "brep") BOOST_TEST(all_reals_in(e, text), ext << ": " << doc.curves[i].name << "'s reals are in the file");
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(random_documents_read_back_bit_for_bit) {
  std::mt19937 rng(20261213);
  check_round_trips(random_document<3>(rng), "random3");
  check_round_trips(random_document<2>(rng), "random2");
}

namespace {

// Three open cubic curves joined end to end (the middle one run reversed) and a wire
// through them; 1/3 and 0.1 among the poles.
DocumentOf<3> wired_document() {
  DocumentOf<3> doc;
  auto bez = [](Vec<3> a, Vec<3> b, Vec<3> c, Vec<3> d) { return BezierSource<3>{{a, b, c, d}, {}}; };
  doc.curves.emplace_back("roof", bez({{0, 0, 0}}, {{1.0 / 3, 1, 0}}, {{2, 1, 0.1}}, {{3, 0, 0}}));
  doc.curves.emplace_back("side", bez({{3, -3, 0}}, {{4, -2, 0}}, {{4, -1, 0}}, {{3, 0, 0}}));
  doc.curves.emplace_back("floor", bez({{3, -3, 0}}, {{2, -4, 0}}, {{1, -4, 0}}, {{0, 0, 0}}));
  Wire w;
  w.name = "outline";
  w.curves = {std::size_t{0}, std::string("side"), std::size_t{2}};
  w.reversed = {false, true, false};
  doc.wires.push_back(w);
  return doc;
}

// The wires of a shape, each as its edges in connection order (BRepTools_WireExplorer
// follows shared vertices) with their orientations.
std::vector<std::vector<TopAbs_Orientation>> wire_orientations(const TopoDS_Shape& shape) {
  std::vector<std::vector<TopAbs_Orientation>> out;
  for (TopExp_Explorer ex(shape, TopAbs_WIRE); ex.More(); ex.Next()) {
    out.emplace_back();
    for (BRepTools_WireExplorer we(TopoDS::Wire(ex.Current())); we.More(); we.Next())
      out.back().push_back(we.Orientation());
  }
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(wires_become_wires_with_shared_vertices) {
  const auto doc = wired_document();
  const TopoDS_Shape shape = occt::to_occt_shape(Document(doc));
  const auto wires = wire_orientations(shape);
  BOOST_REQUIRE(wires.size() == 1u);
  // All three edges chained through shared vertices, the middle one reversed.
  BOOST_TEST((wires[0] == std::vector<TopAbs_Orientation>{TopAbs_FORWARD, TopAbs_REVERSED, TopAbs_FORWARD}));
  TopTools_IndexedMapOfShape edges, vertices;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  TopExp::MapShapes(shape, TopAbs_VERTEX, vertices);
  BOOST_TEST(edges.Extent() == 3);     // the wire uses the curves' edges, not copies
  BOOST_TEST(vertices.Extent() == 3);  // a closed triangle of curves: three shared ends

  for (const std::string ext : {"brep", "stp", "igs"}) {
    const std::string path = temp_path("wired." + ext);
    const auto notes = occt::write_file(path, Document(doc));
    const TopoDS_Shape back = ext == "brep" ? read_brep(path) : ext == "stp" ? read_step(path) : read_iges(path);
    const auto read = wire_orientations(back);
    bool chained = false;  // some wire chains three edges
    for (const auto& w : read) chained = chained || w.size() == 3u;
    if (ext == "igs") {
      // An IGES composite curve (102) has no sense flag: OCCT would write a reversed copy of
      // "side", so the wire is left out, and said so; the curves are written.
      BOOST_TEST(!chained);
      BOOST_REQUIRE(notes.size() == 1u);
      BOOST_TEST(notes[0] == "wires[0] 'outline' is not written as a wire in IGES (its curves are): it runs "
                             "curves[1] 'side' reversed, and IGES keeps a reversed copy of it");
      continue;
    }
    BOOST_TEST(notes.empty(), ext);
    BOOST_TEST(chained, ext << " keeps the wire");
    if (ext == "brep") BOOST_TEST((read == wires));
  }
}

BOOST_AUTO_TEST_CASE(step_names_units_and_decimal_points) {
  auto doc = wired_document();
  doc.units = "inch";
  const std::string path = temp_path("named.step");
  occt::write_file(path, Document(doc));
  const std::string text = file_text(path);
  BOOST_TEST(text.find("TRIMMED_CURVE('roof'") != std::string::npos);
  BOOST_TEST(text.find("COMPOSITE_CURVE('outline'") != std::string::npos);
  BOOST_TEST(text.find("0.33333333333333331") != std::string::npos);  // OCCT alone: 0.333333333333
  BOOST_TEST(text.find("CONVERSION_BASED_UNIT('INCH'") != std::string::npos);
  // Every real keeps its decimal point: no digits followed by an exponent without one.
  BOOST_TEST(!std::regex_search(text, std::regex("[(,]-?[0-9]+E[-+]?[0-9]")));
  // Inches read back as inches: the poles are not scaled.
  STEPControl_Reader reader;
  BOOST_REQUIRE(reader.ReadFile(path.c_str()) == IFSelect_RetDone);
  reader.SetSystemLengthUnit(25.4);
  reader.TransferRoots();
  const auto read = edge_curves(reader.OneShape());
  BOOST_TEST(found(expected_curves(doc), read) == std::vector<bool>(3, true), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(iges_lines_have_80_columns) {
  std::mt19937 rng(5);
  const std::string path = temp_path("columns.iges");
  occt::write_file(path, Document(random_document<3>(rng)));
  std::ifstream in(path);
  std::string line;
  std::size_t lines = 0, bad = 0;
  while (std::getline(in, line)) {
    ++lines;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.size() != 80 || std::string("SGDPT").find(line[72]) == std::string::npos) ++bad;
  }
  BOOST_TEST(lines > 100u);
  BOOST_TEST(bad == 0u);
  BOOST_TEST(file_text(path).find("0.33333333333333331") != std::string::npos);  // OCCT alone: 0.333333333
}

BOOST_AUTO_TEST_CASE(refusals_name_the_file_and_the_curve) {
  auto doc = wired_document();
  const Document d(doc);
  BOOST_TEST(error_message([&] { occt::write_file("out.json", d); }) ==
             "out.json: unknown file type '.json': OCCT files are .stp .step .igs .iges .brep");
  BOOST_TEST(error_message([&] { occt::write_file("/nonexistent-dir/x.stp", d); }) ==
             "/nonexistent-dir/x.stp: cannot be opened for writing");
  BOOST_TEST(error_message([&] { occt::write_file("/nonexistent-dir/x.BREP", d); }) ==
             "/nonexistent-dir/x.BREP: cannot be opened for writing");
  // A negative real below 1e-99 that needs 17 digits would overflow OCCT's char[24].
  auto tiny = doc;
  auto source = std::get<BezierSource<3>>(tiny.curves[1].source);
  source.poles[1][2] = -1.2345678901234567e-300;
  tiny.curves[1] = DocumentCurve<3>("side", source);
  const std::string msg = error_message([&] { occt::write_file(temp_path("tiny.igs"), Document(tiny)); });
  BOOST_TEST(msg.find("curves[1] 'side': poles[1][2] = -1.2345678901234568e-300 cannot be written exactly") != std::string::npos, msg);
  // BREP prints with 17 digits and has no such limit.
  BOOST_CHECK_NO_THROW(occt::write_file(temp_path("tiny.brep"), Document(tiny)));
  // Degree 26 is above OCCT's maximum, and castel's (limits.hpp): no such document is built.
  DocumentOf<2> high;
  BezierSource<2> b;
  for (int i = 0; i <= 26; ++i) b.poles.push_back({{double(i), double(i % 3)}});
  BOOST_TEST(error_message([&] { high.curves.emplace_back("tall", b); }) ==
             "degree = 26 exceeds castel's largest degree, 25 (OCCT's too)");
}
