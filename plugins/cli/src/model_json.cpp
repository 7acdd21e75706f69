#include "model_json.hpp"

#include "castel/error.hpp"

namespace castel::cli {

namespace {

const char* format_name(occt::FileFormat f) {
  switch (f) {
    case occt::FileFormat::step: return "step";
    case occt::FileFormat::iges: return "iges";
    case occt::FileFormat::brep: return "brep";
  }
  return "step";
}

occt::FileFormat format_of(const std::string& name) {
  if (name == "step") return occt::FileFormat::step;
  if (name == "iges") return occt::FileFormat::iges;
  if (name == "brep") return occt::FileFormat::brep;
  throw Error("the reader's model has an unknown format '" + name + "'");
}

nlohmann::json curve_json(const BSpline<3>& c) {
  nlohmann::json poles = nlohmann::json::array();
  for (const auto& p : c.poles()) poles.push_back({p[0], p[1], p[2]});
  return {{"degree", c.degree()},
          {"knots", c.knots()},
          {"poles", std::move(poles)},
          {"weights", c.weights()},
          {"periodic", c.is_periodic()}};
}

BSpline<3> curve_from_json(const nlohmann::json& j) {
  std::vector<Vec<3>> poles;
  for (const auto& p : j.at("poles")) poles.push_back({p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>()});
  return BSpline<3>(j.at("degree").get<int>(), j.at("knots").get<std::vector<double>>(), std::move(poles),
                    j.at("weights").get<std::vector<double>>(), j.at("periodic").get<bool>());
}

}  // namespace

nlohmann::json model_json(const occt::Model& m) {
  nlohmann::json curves = nlohmann::json::array(), wires = nlohmann::json::array(),
                 skipped = nlohmann::json::array();
  for (const auto& c : m.curves)
    curves.push_back({{"name", c.name},
                      {"curve", curve_json(c.curve)},
                      {"source", c.source},
                      {"exact", c.exact},
                      {"error", c.error},
                      {"edge", c.edge},
                      {"free", c.free}});
  for (const auto& w : m.wires)
    wires.push_back({{"name", w.name}, {"curves", w.curves}, {"reversed", w.reversed}, {"closed", w.closed}, {"face", w.face}});
  for (const auto& s : m.skipped) skipped.push_back({{"edge", s.edge}, {"reason", s.reason}});
  return {{"file", m.file},     {"format", format_name(m.format)}, {"units", m.units},
          {"curves", curves},   {"wires", wires},                  {"skipped", skipped},
          {"warnings", m.warnings}, {"faces", m.faces},            {"edges", m.edges}};
}

occt::Model model_from_json(const nlohmann::json& j) {
  try {
    occt::Model m;
    m.file = j.at("file").get<std::string>();
    m.format = format_of(j.at("format").get<std::string>());
    m.units = j.at("units").get<std::string>();
    for (const auto& c : j.at("curves"))
      m.curves.push_back({c.at("name").get<std::string>(), curve_from_json(c.at("curve")),
                          c.at("source").get<std::string>(), c.at("exact").get<bool>(), c.at("error").get<double>(),
                          c.at("edge").get<std::size_t>(), c.at("free").get<bool>()});
    for (const auto& w : j.at("wires"))
      m.wires.push_back({w.at("name").get<std::string>(), w.at("curves").get<std::vector<std::size_t>>(),
                         w.at("reversed").get<std::vector<bool>>(), w.at("closed").get<bool>(),
                         w.at("face").get<std::size_t>()});
    for (const auto& s : j.at("skipped"))
      m.skipped.push_back({s.at("edge").get<std::size_t>(), s.at("reason").get<std::string>()});
    m.warnings = j.at("warnings").get<std::vector<std::string>>();
    m.faces = j.at("faces").get<std::size_t>();
    m.edges = j.at("edges").get<std::size_t>();
    return m;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("the reader's model is not as castel writes it: ") + e.what());
  }
}

}  // namespace castel::cli
