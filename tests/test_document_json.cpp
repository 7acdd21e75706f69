#include <boost/test/unit_test.hpp>
#include <cstring>
#include <random>

#include "castel/error.hpp"
#include "castel/json/document_json.hpp"
#include "support.hpp"

using namespace castel;

namespace {

std::string error_of(const std::string& text) {
  return test::error_message([&] { json::read_document(text, "doc.json"); });
}

std::string doc_with(const std::string& curve) {
  return R"({"castel": 1, "curves": [)" + curve + "]}";
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

BOOST_AUTO_TEST_CASE(reads_the_bundled_sample) {
  const Document doc = json::read_document_file(CASTEL_SOURCE_DIR "/data/samples/lecture.json");
  BOOST_TEST(doc.index() == 0u);  // 2D
  const auto& d = std::get<DocumentOf<2>>(doc);
  BOOST_TEST(d.units == "mm");
  BOOST_TEST(d.curves.size() == 6u);
  BOOST_TEST(d.curves[d.select("roof_arc")].name == "roof_arc");
  BOOST_TEST(d.select("3") == 3u);
  const auto chains = d.resolve_wires();
  BOOST_TEST(chains.size() == 1u);
  BOOST_TEST(chains[0].size() == 5u);
  // Consecutive curves of the wire meet (G0), as the sample was written.
  for (std::size_t i = 0; i + 1 < chains[0].size(); ++i) {
    const auto& a = d.curves[chains[0][i]].curve;
    const auto& b = d.curves[chains[0][i + 1]].curve;
    const auto pa = derivatives_of<2>(a, domain_of<2>(a).last, 0, Extrapolation::error)[0];
    const auto pb = derivatives_of<2>(b, domain_of<2>(b).first, 0, Extrapolation::error)[0];
    BOOST_TEST(distance(pa, pb) <= 1e-12);
  }
  BOOST_CHECK_THROW(d.select("nope"), Error);
  BOOST_CHECK_THROW(d.select("6"), Error);
}

// Every double written reads back with the same bits, whatever its magnitude.
BOOST_AUTO_TEST_CASE(numbers_round_trip_bit_for_bit) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mant(-1, 1);
  std::uniform_int_distribution<int> expo(-300, 300);
  DocumentOf<3> doc;
  doc.units = "inch";
  std::vector<Vec3> poles(12);
  std::vector<double> weights(12);
  for (auto& p : poles)
    for (int i = 0; i < 3; ++i) p[i] = std::ldexp(mant(rng), expo(rng) / 4);
  for (auto& w : weights) w = std::ldexp(std::fabs(mant(rng)) + 1e-3, expo(rng) / 30);
  poles[0][0] = 0.1;
  poles[0][1] = 1.0 / 3.0;
  poles[0][2] = 5e-324;  // the smallest subnormal
  doc.curves.emplace_back("b", BezierSource<3>{poles, weights});
  std::vector<double> knots{0, 0, 0, 0.1, 0.2 + 0.1, 1.0 / 7, 1, 1, 1};
  std::sort(knots.begin(), knots.end());
  doc.curves.emplace_back("s", BSplineSource<3>{2, knots, std::vector<Vec3>(poles.begin(), poles.begin() + 6), {}, false});
  doc.curves.emplace_back("", HermiteSource<3>{{poles[0], poles[1]}, {poles[2], poles[3]}, {0.25, 0.75}, {}});
  doc.curves.emplace_back("l", LagrangeSource<3>{{poles[4], poles[5], poles[6]}, {}, Parametrization::centripetal});
  doc.curves.emplace_back("p", PolylineSource<3>{{poles[7], poles[8]}, {-1.5, 2.25}, {}});
  doc.wires.push_back({"w", {std::string("b"), std::size_t{2}}, {false, true}, true});
  doc.wires.push_back({"v", {std::size_t{0}}, {}, std::nullopt});
  const std::string text = json::write_document(doc);
  const Document back = json::read_document(text);
  BOOST_TEST(json::write_document(back) == text);
  const auto& d = std::get<DocumentOf<3>>(back);
  BOOST_TEST(d.units == "inch");
  const auto& b = std::get<BezierSource<3>>(d.curves[0].source);
  for (std::size_t i = 0; i < poles.size(); ++i) {
    for (int j = 0; j < 3; ++j) BOOST_TEST(same_bits(b.poles[i][j], poles[i][j]));
    BOOST_TEST(same_bits(b.weights[i], weights[i]));
  }
  const auto& s = std::get<BSplineSource<3>>(d.curves[1].source);
  for (std::size_t i = 0; i < knots.size(); ++i) BOOST_TEST(same_bits(s.knots[i], knots[i]));
  BOOST_TEST((std::get<LagrangeSource<3>>(d.curves[3].source).parametrization == Parametrization::centripetal));
  BOOST_TEST(std::get<PolylineSource<3>>(d.curves[4].source).params[1] == 2.25);
  BOOST_TEST(std::get<std::size_t>(d.wires[0].curves[1]) == 2u);
  BOOST_TEST((d.wires[0].reversed == std::vector<bool>{false, true}));
  BOOST_TEST((d.wires[0].closed == std::optional<bool>(true)));
  BOOST_TEST(!d.wires[1].closed.has_value());  // not said: not written, not invented
}

BOOST_AUTO_TEST_CASE(bad_documents_say_what_and_where) {
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": [[0, 0], [1, 1]], "weights": [1, 0]})")) ==
             "doc.json: curves[0].weights[1] = 0 must be finite and > 0");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": [[0, 0], [1, 1e999]]})")) ==
             "doc.json: malformed JSON: number overflow parsing '1e999' at line 1, column 67");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": [[0, 0], [1, null]]})")) ==
             "doc.json: curves[0].poles[1][1] must be a number, got null");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": [[0, 0], [1, 1]]}, {"kind": "polyline", "points": [[0, 0, 0], [1, 1, 1]]})")) ==
             "doc.json: curves[1].points[0] has 3 coordinates, but the document is 2D: points may not mix 2D and 3D");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": [[0, 0]]})")) ==
             "doc.json: curves[0].poles: at least 2 are needed, got 1");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bezier", "poles": []})")) ==
             "doc.json: curves[0].poles: at least 2 are needed, got 0");
  BOOST_TEST(error_of(doc_with(R"({"kind": "spiral", "poles": [[0, 0], [1, 1]]})")) ==
             "doc.json: curves[0].kind \"spiral\" is not one of bezier, bspline, hermite, lagrange, polyline, "
             "cardinal, kochanek_bartels, natural_cubic, beta_spline");
  BOOST_TEST(error_of(doc_with(R"({"kind": "lagrange", "points": [[0, 0], [1, 1], [2, 0]], "params": [0, 1, 1]})")) ==
             "doc.json: curves[0].params must be strictly increasing: params[2] = 1 <= params[1] = 1");
  BOOST_TEST(error_of(doc_with(R"({"kind": "bspline", "degree": 3, "knots": [0, 0, 0, 0, 0.4, 0.3, 1, 1, 1], "poles": [[0,0],[1,0],[2,0],[3,0],[4,0]]})")) ==
             "doc.json: curves[0].knots must be non-decreasing: knots[5] = 0.3 < knots[4] = 0.4");
  BOOST_TEST(error_of(doc_with(R"({"kind": "hermite", "points": [[0, 0], [1, 1]]})")) ==
             "doc.json: curves[0] has no \"tangents\"");
  BOOST_TEST(error_of(doc_with(R"({"poles": [[0, 0], [1, 1]]})")) == "doc.json: curves[0] has no \"kind\"");
  BOOST_TEST(error_of(R"({"castel": 1, "curves": [{"name": "a", "kind": "polyline", "points": [[0,0],[1,1]]}], "wires": [{"curves": ["a", "b"]}]})") ==
             "doc.json: wires[0].curves[1] = 'b' names no curve");
  BOOST_TEST(error_of(R"({"castel": 2, "curves": []})") == "doc.json: castel 2 is not a document version this castel reads (1)");
  BOOST_TEST(error_of(R"({"curves": []})") ==
             "doc.json: the document has no \"castel\" version field (expected \"castel\": 1)");
  BOOST_TEST(error_of("[1, 2]") == "doc.json: the document must be a JSON object, got an array");
  const std::string malformed = error_of(R"({"castel": 1, "curves": [)");
  BOOST_TEST(malformed.rfind("doc.json: malformed JSON: parse error", 0) == 0u, malformed);
  BOOST_TEST(malformed.find("line 1") != std::string::npos, malformed);
  BOOST_CHECK_THROW(json::read_document_file("/nonexistent/x.json"), Error);
}

// Every kind of DESIGN.md's document (data/samples/families.json) reads, builds and writes
// back to a document that reads as the same sources and evaluates bit for bit the same.
BOOST_AUTO_TEST_CASE(every_family_round_trips) {
  const Document doc = json::read_document_file(CASTEL_SOURCE_DIR "/data/samples/families.json");
  const auto& d = std::get<DocumentOf<2>>(doc);
  BOOST_REQUIRE(d.curves.size() == 14u);
  const std::vector<std::string> kinds{"bspline",       "bezier",        "hermite",
                                       "cardinal",      "cardinal",      "kochanek_bartels",
                                       "natural_cubic", "natural_cubic", "beta_spline",
                                       "lagrange",      "polyline",      "kochanek_bartels",
                                       "beta_spline",   "natural_cubic"};
  for (std::size_t i = 0; i < kinds.size(); ++i) BOOST_TEST(kind_name(d.curves[i].source) == kinds[i]);
  const auto& kb = std::get<KochanekBartelsSource<2>>(d.curves[5].source);
  BOOST_TEST(kb.tension == std::vector<double>{0.0});
  BOOST_TEST(kb.bias == (std::vector<double>{0, 0.5, -0.5, 0}));
  const auto& clamp = std::get<NaturalCubicSource<2>>(d.curves[7].source);
  BOOST_TEST(std::string(to_string(clamp.end)) == "clamped");
  BOOST_TEST(std::string(to_string(clamp.parametrization)) == "centripetal");
  BOOST_REQUIRE(clamp.end_tangent.has_value());
  BOOST_TEST((*clamp.end_tangent)[1] == 1.0);

  const Document again = json::read_document(json::write_document(doc), "again.json");
  const auto& e = std::get<DocumentOf<2>>(again);
  BOOST_REQUIRE(e.curves.size() == d.curves.size());
  for (std::size_t i = 0; i < d.curves.size(); ++i) {
    BOOST_TEST(kind_name(e.curves[i].source) == kind_name(d.curves[i].source));
    const Domain dom = domain_of<2>(d.curves[i].curve);
    BOOST_TEST(domain_of<2>(e.curves[i].curve).first == dom.first);
    BOOST_TEST(domain_of<2>(e.curves[i].curve).last == dom.last);
    for (int k = 0; k <= 16; ++k) {
      const double t = dom.first + dom.length() * k / 16.0;
      const auto a = derivatives_of<2>(d.curves[i].curve, t, 2, Extrapolation::error);
      const auto b = derivatives_of<2>(e.curves[i].curve, t, 2, Extrapolation::error);
      for (std::size_t j = 0; j < a.size(); ++j)
        for (int c = 0; c < 2; ++c) BOOST_TEST(same_bits(a[j][c], b[j][c]), "curve " << i << " t " << t);
    }
  }
  // The families interpolate their points (the natural cubic at its given params).
  const auto& nat = std::get<BSpline<2>>(d.curves[6].curve);
  BOOST_TEST(norm(nat.evaluate(1.0) - Vec<2>{{1, 1}}) <= 1e-15);
  // The closed ones are periodic B-splines and come back so.
  for (std::size_t i : {4u, 11u, 12u, 13u}) {
    BOOST_TEST(std::get<BSpline<2>>(d.curves[i].curve).is_periodic(), "curve " << i);
    BOOST_TEST(std::get<BSpline<2>>(e.curves[i].curve).is_periodic(), "curve " << i);
  }
  BOOST_TEST(std::get<KochanekBartelsSource<2>>(e.curves[11].source).tension == (std::vector<double>{0, 0.5, 0, -0.5}));
  BOOST_TEST(std::get<BetaSplineSource<2>>(e.curves[12].source).closed);
}

BOOST_AUTO_TEST_CASE(bad_family_fields_say_what_and_where) {
  BOOST_TEST(error_of(doc_with(R"({"kind": "natural_cubic", "points": [[0, 0], [1, 1], [2, 0]], "end": "free"})")) ==
             "doc.json: curves[0].end is not valid: end condition 'free' is not one of natural, clamped, not_a_knot, periodic");
  BOOST_TEST(error_of(doc_with(R"({"kind": "natural_cubic", "points": [[0, 0], [1, 1], [2, 0]], "start_tangent": [1, 0]})")) ==
             "doc.json: curves[0] has start_tangent or end_tangent, which only \"end\": \"clamped\" uses");
  BOOST_TEST(error_of(doc_with(R"({"kind": "kochanek_bartels", "points": [[0, 0], [1, 1], [2, 0]], "bias": "x"})")) ==
             "doc.json: curves[0].bias must be a number or an array of numbers, got a string");
  BOOST_TEST(error_of(doc_with(R"({"kind": "cardinal", "points": [[0, 0], [1, 1], [2, 0]], "closed": 1})")) ==
             "doc.json: curves[0].closed must be true or false, got a number");
  // A key the document, a wire or a kind does not take is refused, not ignored.
  BOOST_TEST(error_of(R"({"castel": 1, "unit": "mm", "curves": []})") ==
             "doc.json: the document has \"unit\", which castel 1 does not read (it reads castel, units, curves, wires)");
  BOOST_TEST(error_of(R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, 1]]}],
                          "wires": [{"curves": [0], "periodic": true}]})") ==
             "doc.json: wires[0] has \"periodic\", which a wire does not take (it takes name, curves, reversed, closed)");
  BOOST_TEST(error_of(R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, 1]]}],
                          "wires": [{"curves": [0], "closed": "yes"}]})") ==
             "doc.json: wires[0].closed must be true or false, got a string");
  BOOST_TEST(error_of(R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, 1]]}],
                          "wires": [{"curves": [0, 0], "reversed": [true]}]})") ==
             "doc.json: wires[0].reversed has 1 flags for 2 curves (one per curve, or none)");
  BOOST_TEST(error_of(R"({"castel": 1, "curves": [{"kind": "bezier", "poles": [[0, 0], [1, 1]]}],
                          "wires": [{"curves": [0], "reversed": [1]}]})") ==
             "doc.json: wires[0].reversed[0] must be true or false, got a number");
  BOOST_TEST(error_of(doc_with(R"({"kind": "polyline", "points": [[0, 0], [1, 1]], "closed": true})")) ==
             "doc.json: curves[0] has \"closed\", which a polyline curve does not take (it takes points, params, parametrization)");
  BOOST_TEST(error_of(doc_with(R"({"kind": "cardinal", "points": [[0, 0], [1, 1], [2, 0]], "tenson": 0.5})")) ==
             "doc.json: curves[0] has \"tenson\", which a cardinal curve does not take (it takes points, tension, alpha, closed)");
  BOOST_TEST(error_of(doc_with(R"({"kind": "natural_cubic", "points": [[0, 0], [1, 1], [2, 0]], "closed": true})")) ==
             "doc.json: curves[0] has \"closed\", which a natural_cubic curve does not take (it takes points, params, "
             "parametrization, end, start_tangent, end_tangent); a natural cubic closes with \"end\": \"periodic\"");
  // The families' own refusals arrive with the curve's place in the document.
  const std::string beta = error_of(doc_with(R"({"kind": "beta_spline", "poles": [[0, 0], [1, 1], [2, 0], [3, 1]], "beta1": 0})"));
  BOOST_TEST(beta.rfind("doc.json: curves[0].beta1", 0) == 0u, beta);
}
