// The bundled car-body sample (data/samples/README.md): every joint, interior knot and seam
// has exactly the continuity the README states, at the occt and class-a presets, read from
// the JSON, STEP and IGES files; the generator rebuilds the committed JSON bit for bit; the
// STEP and IGES files keep every pole and knot bit for bit.
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "carbody_sample.hpp"
#include "castel/canonical_conversion.hpp"
#include "castel/curve_continuity.hpp"
#include "castel/format.hpp"
#include "castel/json/document_json.hpp"
#if CASTEL_TEST_WITH_OCCT
#include "castel/occt/model.hpp"
#endif

using namespace castel;

namespace {

const std::string sample_dir = std::string(CASTEL_SOURCE_DIR) + "/data/samples/";

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  BOOST_REQUIRE_MESSAGE(in, path << " cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

DocumentOf<3> sample_json() {
  return std::get<DocumentOf<3>>(json::read_document_file(sample_dir + "carbody.json"));
}

// The presets of castel analyze (command_analyze.cpp): occt is ContinuityTolerances' default.
ContinuityTolerances occt_preset() { return {}; }
ContinuityTolerances class_a_preset() {
  ContinuityTolerances t;
  t.position = 1e-3;
  t.angle_deg = 0.01;
  t.curvature = 0.005;
  t.derivative = 1e-4;
  return t;
}

// One measured place: "a > b" for a wire joint, "curve knot t" for an interior knot, "curve
// seam" for a closed curve's seam.
std::map<std::string, JointContinuity> measure(const DocumentOf<3>& doc, const ContinuityTolerances& tol) {
  std::map<std::string, JointContinuity> places;
  std::vector<BSpline<3>> curves;
  for (const auto& c : doc.curves) curves.push_back(as_bspline<3>(c.curve).curve);
  for (std::size_t i = 0; i < curves.size(); ++i) {
    for (const auto& k : knot_continuity(curves[i], tol))
      places.emplace(doc.curves[i].name + " knot " + fmt_number(k.t), k.joint);
    if (const auto s = seam_continuity(curves[i], tol)) places.emplace(doc.curves[i].name + " seam", *s);
  }
  const auto chains = doc.resolve_wires();
  for (std::size_t w = 0; w < chains.size(); ++w) {
    std::vector<ChainLink<3>> links;
    const auto& reversed = doc.wires[w].reversed;
    for (std::size_t j = 0; j < chains[w].size(); ++j)
      links.push_back({&curves[chains[w][j]], !reversed.empty() && reversed[j]});
    const bool closed = doc.wires[w].closed.value_or(false);
    const auto joints = chain_continuity(links, closed, tol);
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const std::size_t a = chains[w][j], b = chains[w][(j + 1) % chains[w].size()];
      places.emplace(doc.curves[a].name + " > " + doc.curves[b].name, joints[j]);
    }
  }
  return places;
}

// The README's table: the true G and C of every place, by construction, and the design
// values where the construction sets them (speed ratio; curvature out / in).
struct Truth {
  int G, C;
  double speed_ratio = 0;      // 0: not set by the construction
  double curvature_ratio = 0;  // 0: not set
};

const std::map<std::string, Truth>& truth() {
  static const std::map<std::string, Truth> t{
      {"bonnet > windscreen", {0, 0}},
      {"windscreen > roof", {2, 0, 1.25}},
      {"roof knot 0.3", {3, 3, 1}},
      {"roof knot 0.65", {3, 3, 1}},
      {"roof > rear_window", {3, 0, 0.8, 1}},
      {"rear_window > boot_lid", {1, 1, 1, 1.25}},
      {"boot_lid > tail", {0, 0}},
      {"tail knot 0.5", {1, 0, 1.5}},
      {"tail > sill", {2, 2, 1, 1}},
      {"sill knot 0.3", {2, 2, 1}},
      {"sill knot 0.65", {1, 1, 1}},
      {"sill > nose", {1, 0, 0.7, 0.8}},
      {"nose > bonnet", {3, 3, 1, 1}},
      {"arch_front > arch_crown", {3, 1, 1, 1}},
      {"arch_crown knot 0.5", {3, 3, 1}},
      {"arch_crown > arch_rear", {2, 0, 0.5, 1}},
      {"shoulder_front > shoulder_mid", {3, 0, 0.8, 1}},
      {"shoulder_mid knot 0.3", {3, 3, 1}},
      {"shoulder_mid knot 0.55", {2, 2, 1}},
      {"shoulder_mid > shoulder_rear", {1, 0, 0.5, 1}},
  };
  return t;
}

// The fits' places, as measured (README): every interior knot of the cubic fits C2 G2.
Truth fit_truth(const std::string& place) {
  if (place == "tennis_ball_seam seam") return {0, 0};
  return {2, 2, 1};
}

bool is_fit(const std::string& place) {
  return place.rfind("helix ", 0) == 0 || place.rfind("tennis_ball_seam ", 0) == 0;
}

void check_truth(const DocumentOf<3>& doc, const std::string& format) {
  for (const auto& [preset, tol] : {std::pair{"occt", occt_preset()}, std::pair{"class-a", class_a_preset()}}) {
    const auto places = measure(doc, tol);
    std::size_t designed = 0, fitted = 0;
    for (const auto& [place, j] : places) {
      BOOST_TEST_MESSAGE(format << ", " << preset << ": " << place << ": G" << j.G << " C" << j.C << ", angle "
                                << j.angle_deg << " deg, speed ratio " << j.speed_ratio.value_or(-1) << ", K in "
                                << j.curvature_in << " out " << j.curvature_out << ", K rel " << j.curvature_vector_rel
                                << ", K angle " << j.curvature_angle_deg << " deg, dK/ds rel " << j.curvature_rate_rel
                                << ", D1..D3 rel " << j.derivative_rel[1] << " " << j.derivative_rel[2] << " "
                                << j.derivative_rel[3] << (j.reason.empty() ? "" : ", ") << j.reason);
      BOOST_TEST_CONTEXT(format << ", " << preset << ": " << place) {
        const bool fit = is_fit(place);
        const auto found = truth().find(place);
        BOOST_TEST((fit || found != truth().end()), "a place the README does not state");
        if (!fit && found == truth().end()) continue;
        const Truth t = fit ? fit_truth(place) : found->second;
        (fit ? fitted : designed) += 1;
        BOOST_TEST(j.G == t.G);
        BOOST_TEST(j.C == t.C);
        if (t.speed_ratio > 0) {
          BOOST_TEST_REQUIRE(j.speed_ratio.has_value());
          BOOST_TEST(*j.speed_ratio == t.speed_ratio, boost::test_tools::tolerance(1e-9));
        }
        if (t.curvature_ratio > 0) {
          BOOST_TEST_REQUIRE(j.curvature_measured);
          BOOST_TEST(j.curvature_out / j.curvature_in == t.curvature_ratio, boost::test_tools::tolerance(1e-9));
        }
      }
    }
    BOOST_TEST(designed == truth().size());  // every stated place measured
    BOOST_TEST(fitted > 20u);
  }
}

}  // namespace

BOOST_AUTO_TEST_CASE(generator_reproduces_the_committed_json) {
  const std::string generated = json::write_document(Document(cli::carbody_sample()));
  const std::string committed = file_text(sample_dir + "carbody.json");
  BOOST_TEST(generated.size() == committed.size());
  BOOST_TEST((generated == committed), "castel sample -o data/samples would change carbody.json");
}

BOOST_AUTO_TEST_CASE(json_has_the_stated_continuity) {
  const auto doc = sample_json();
  BOOST_TEST(doc.curves.size() == 16u);
  BOOST_TEST(doc.wires.size() == 3u);
  check_truth(doc, "carbody.json");
}

BOOST_AUTO_TEST_CASE(stated_margins_hold) {
  // Each verdict sits far from both presets' tolerances (README, "Margins"): at the occt
  // preset, the G0 corners turn by more than 10 degrees, every G1-not-G2 place differs in
  // curvature vector by at least 10%, every G2-not-G3 place in dK/ds by at least 10%, and the
  // smooth places match to 1e-9.
  const auto places = measure(sample_json(), occt_preset());
  for (const auto& [place, j] : places) {
    BOOST_TEST_CONTEXT(place) {
      if (j.G == 0) BOOST_TEST(j.angle_deg > (is_fit(place) ? 0.2 : 10.0));  // the seam fit: 0.275
      if (j.G >= 1) BOOST_TEST(j.angle_deg < 1e-9);
      if (j.G == 1) BOOST_TEST(j.curvature_vector_rel > 0.1);
      if (j.G >= 2) BOOST_TEST(j.curvature_vector_rel < 1e-9);
      if (j.G == 2) BOOST_TEST(j.curvature_rate_rel > 0.1);
      if (j.G == 3) BOOST_TEST(j.curvature_rate_rel < 1e-9);
      for (int k = 1; k <= 3; ++k) {
        if (j.C >= k) BOOST_TEST(j.derivative_rel[k] < 1e-9);
        if (j.C == k - 1 && j.G >= k) BOOST_TEST(j.derivative_rel[k] > 0.01);
      }
    }
  }
}

#if CASTEL_TEST_WITH_OCCT

BOOST_AUTO_TEST_CASE(step_and_iges_have_the_stated_continuity) {
  for (const std::string name : {"carbody.stp", "carbody.igs"}) {
    auto doc = occt::to_document(occt::read_model(sample_dir + name));
    // IGES keeps no curve names: the curves come in the JSON's order (the next test checks
    // it pole by pole), so they take its names.
    const auto json_doc = sample_json();
    BOOST_TEST_REQUIRE(doc.curves.size() == json_doc.curves.size());
    for (std::size_t i = 0; i < doc.curves.size(); ++i)
      if (doc.curves[i].name.empty()) doc.curves[i].name = json_doc.curves[i].name;
    BOOST_TEST(doc.curves.size() == 16u);
    BOOST_TEST(doc.wires.size() == 3u);
    check_truth(doc, name);
  }
}

BOOST_AUTO_TEST_CASE(step_and_iges_keep_every_pole_bit_for_bit) {
  const auto json_doc = sample_json();
  for (const std::string name : {"carbody.stp", "carbody.igs"}) {
    const auto model = occt::read_model(sample_dir + name);
    BOOST_TEST_REQUIRE(model.curves.size() == json_doc.curves.size());
    for (std::size_t i = 0; i < model.curves.size(); ++i) {
      BOOST_TEST_CONTEXT(name << ": curve " << i << " " << json_doc.curves[i].name) {
        const auto expected = as_bspline<3>(json_doc.curves[i].curve).curve;
        const auto& got = model.curves[i].curve;
        if (name == "carbody.stp") BOOST_TEST(model.curves[i].name == json_doc.curves[i].name);
        BOOST_TEST(got.degree() == expected.degree());
        BOOST_TEST(got.knots() == expected.knots(), boost::test_tools::per_element());
        BOOST_TEST_REQUIRE(got.pole_count() == expected.pole_count());
        for (int k = 0; k < got.pole_count(); ++k)
          for (std::size_t c = 0; c < 3; ++c)
            BOOST_TEST(got.poles()[static_cast<std::size_t>(k)][c] == expected.poles()[static_cast<std::size_t>(k)][c]);
        BOOST_TEST(!got.is_rational());
      }
    }
  }
}

#endif
