#include "castel/json/document_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/limits.hpp"

namespace castel::json {

namespace {

using nlohmann::json;

const char* type_of(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::binary: return "binary data";
    case json::value_t::discarded: return "nothing";
    default: return "a number";
  }
}

// The reader walks the tree with the path of the current value, for messages.
struct Reader {
  std::string path;

  [[noreturn]] void fail(const std::string& what) const { throw Error(path + " " + what); }
  Reader at(const std::string& key) const { return {path.empty() ? key : path + "." + key}; }
  Reader at(std::size_t i) const { return {path + "[" + std::to_string(i) + "]"}; }

  double number(const json& j) const {
    if (!j.is_number()) fail(std::string("must be a number, got ") + type_of(j));
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail("is " + fmt_number(x));
    return x;
  }
  std::string string(const json& j) const {
    if (!j.is_string()) fail(std::string("must be a string, got ") + type_of(j));
    return j.get<std::string>();
  }
  bool boolean(const json& j) const {
    if (!j.is_boolean()) fail(std::string("must be true or false, got ") + type_of(j));
    return j.get<bool>();
  }
  const json& array(const json& j) const {
    if (!j.is_array()) fail(std::string("must be an array, got ") + type_of(j));
    return j;
  }
  std::vector<double> numbers(const json& j) const {
    std::vector<double> v;
    for (std::size_t i = 0; i < array(j).size(); ++i) v.push_back(at(i).number(j[i]));
    return v;
  }
  /// A number, or an array of numbers.
  std::vector<double> number_or_numbers(const json& j) const {
    if (j.is_number()) return {number(j)};
    if (!j.is_array()) fail(std::string("must be a number or an array of numbers, got ") + type_of(j));
    return numbers(j);
  }
  template <int D>
  Vec<D> point(const json& j) const {
    array(j);
    if (j.size() != static_cast<std::size_t>(D))
      fail("has " + std::to_string(j.size()) + " coordinates, but the document is " +
           std::to_string(D) + "D: points may not mix 2D and 3D");
    Vec<D> p;
    for (std::size_t i = 0; i < static_cast<std::size_t>(D); ++i) p[i] = at(i).number(j[i]);
    return p;
  }
  template <int D>
  std::vector<Vec<D>> points(const json& j) const {
    std::vector<Vec<D>> v;
    for (std::size_t i = 0; i < array(j).size(); ++i) v.push_back(at(i).point<D>(j[i]));
    return v;
  }
};

const json* find(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& require(const Reader& r, const json& object, const char* key) {
  if (const json* j = find(object, key)) return *j;
  r.fail(std::string("has no \"") + key + "\"");
}

// The dimension: the length of the first point of the first curve that has one.
int document_dimension(const json& curves) {
  for (const auto& c : curves) {
    if (!c.is_object()) continue;
    for (const char* key : {"poles", "points"}) {
      const json* p = find(c, key);
      if (p && p->is_array() && !p->empty() && (*p)[0].is_array()) {
        const auto n = (*p)[0].size();
        if (n == 2 || n == 3) return static_cast<int>(n);
      }
    }
  }
  return 0;
}

template <int D>
void read_interpolation(const Reader& r, const json& c, std::vector<Vec<D>>& points,
                        std::vector<double>& params, Parametrization& p) {
  points = r.at("points").points<D>(require(r, c, "points"));
  if (const json* j = find(c, "params")) params = r.at("params").numbers(*j);
  if (const json* j = find(c, "parametrization")) {
    const Reader rp = r.at("parametrization");
    try {
      p = parse_parametrization(rp.string(*j));
    } catch (const Error& e) {
      rp.fail(std::string("is not valid: ") + e.what());
    }
  }
}

// The keys each kind takes besides "name" and "kind" (DESIGN.md); anything else is refused,
// so that a misspelt or misplaced field ("tenson", "closed" on a polyline) is not ignored.
const std::vector<std::string>* keys_of(const std::string& kind) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> table{
      {"bezier", {"poles", "weights"}},
      {"bspline", {"degree", "knots", "poles", "weights", "periodic"}},
      {"hermite", {"points", "tangents", "params", "parametrization"}},
      {"lagrange", {"points", "params", "parametrization"}},
      {"polyline", {"points", "params", "parametrization"}},
      {"cardinal", {"points", "tension", "alpha", "closed"}},
      {"kochanek_bartels", {"points", "tension", "continuity", "bias", "closed"}},
      {"natural_cubic", {"points", "params", "parametrization", "end", "start_tangent", "end_tangent"}},
      {"beta_spline", {"poles", "beta1", "beta2", "closed"}},
  };
  for (const auto& [k, keys] : table)
    if (k == kind) return &keys;
  return nullptr;
}

// The first key of `object` not in `keys`, if any.
std::optional<std::string> unknown_key(const json& object, const std::vector<std::string>& keys) {
  for (auto it = object.begin(); it != object.end(); ++it)
    if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) return it.key();
  return std::nullopt;
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const auto& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out;
}

void check_keys(const Reader& r, const json& c, const std::string& kind) {
  const auto* keys = keys_of(kind);
  if (!keys) return;  // an unknown kind is refused by read_source
  std::vector<std::string> allowed{"name", "kind"};
  allowed.insert(allowed.end(), keys->begin(), keys->end());
  const auto key = unknown_key(c, allowed);
  if (!key) return;
  std::string hint;
  if (*key == "closed" && kind == "natural_cubic") hint = "; a natural cubic closes with \"end\": \"periodic\"";
  if (*key == "closed" && kind == "bspline") hint = "; a B-spline closes with \"periodic\": true";
  r.fail("has \"" + *key + "\", which a " + kind + " curve does not take (it takes " + joined(*keys) + ")" + hint);
}

template <int D>
CurveSource<D> read_source(const Reader& r, const json& c, const std::string& kind) {
  check_keys(r, c, kind);
  if (kind == "bezier") {
    BezierSource<D> s;
    s.poles = r.at("poles").points<D>(require(r, c, "poles"));
    if (const json* j = find(c, "weights")) s.weights = r.at("weights").numbers(*j);
    return s;
  }
  if (kind == "bspline") {
    BSplineSource<D> s;
    const Reader rd = r.at("degree");
    const json& dj = require(r, c, "degree");
    if (!dj.is_number_integer()) rd.fail(std::string("must be an integer, got ") + type_of(dj));
    const auto degree = dj.get<long long>();
    if (degree < 1 || degree > max_degree)
      rd.fail("= " + std::to_string(degree) + " must lie in [1, " + std::to_string(max_degree) +
              "], castel's largest degree (OCCT's too)");
    s.degree = static_cast<int>(degree);
    s.knots = r.at("knots").numbers(require(r, c, "knots"));
    s.poles = r.at("poles").points<D>(require(r, c, "poles"));
    if (const json* j = find(c, "weights")) s.weights = r.at("weights").numbers(*j);
    if (const json* j = find(c, "periodic")) s.periodic = r.at("periodic").boolean(*j);
    return s;
  }
  if (kind == "hermite") {
    HermiteSource<D> s;
    read_interpolation<D>(r, c, s.points, s.params, s.parametrization);
    s.tangents = r.at("tangents").points<D>(require(r, c, "tangents"));
    return s;
  }
  if (kind == "lagrange") {
    LagrangeSource<D> s;
    read_interpolation<D>(r, c, s.points, s.params, s.parametrization);
    return s;
  }
  if (kind == "polyline") {
    PolylineSource<D> s;
    read_interpolation<D>(r, c, s.points, s.params, s.parametrization);
    return s;
  }
  if (kind == "cardinal") {
    CardinalSource<D> s;
    s.points = r.at("points").points<D>(require(r, c, "points"));
    if (const json* j = find(c, "tension")) s.tension = r.at("tension").number(*j);
    if (const json* j = find(c, "alpha")) s.alpha = r.at("alpha").number(*j);
    if (const json* j = find(c, "closed")) s.closed = r.at("closed").boolean(*j);
    return s;
  }
  if (kind == "kochanek_bartels") {
    KochanekBartelsSource<D> s;
    s.points = r.at("points").points<D>(require(r, c, "points"));
    for (auto [key, values] : {std::pair{"tension", &s.tension}, std::pair{"continuity", &s.continuity},
                               std::pair{"bias", &s.bias}})
      if (const json* j = find(c, key)) *values = r.at(key).number_or_numbers(*j);
    if (const json* j = find(c, "closed")) s.closed = r.at("closed").boolean(*j);
    return s;
  }
  if (kind == "natural_cubic") {
    NaturalCubicSource<D> s;
    read_interpolation<D>(r, c, s.points, s.params, s.parametrization);
    if (const json* j = find(c, "end")) {
      const Reader re = r.at("end");
      try {
        s.end = parse_end_condition(re.string(*j));
      } catch (const Error& e) {
        re.fail(std::string("is not valid: ") + e.what());
      }
    }
    if (const json* j = find(c, "start_tangent")) s.start_tangent = r.at("start_tangent").point<D>(*j);
    if (const json* j = find(c, "end_tangent")) s.end_tangent = r.at("end_tangent").point<D>(*j);
    if (s.end != EndCondition::clamped && (s.start_tangent || s.end_tangent))
      r.fail("has start_tangent or end_tangent, which only \"end\": \"clamped\" uses");
    return s;
  }
  if (kind == "beta_spline") {
    BetaSplineSource<D> s;
    s.poles = r.at("poles").points<D>(require(r, c, "poles"));
    if (const json* j = find(c, "beta1")) s.beta1 = r.at("beta1").number(*j);
    if (const json* j = find(c, "beta2")) s.beta2 = r.at("beta2").number(*j);
    if (const json* j = find(c, "closed")) s.closed = r.at("closed").boolean(*j);
    return s;
  }
  r.at("kind").fail("\"" + kind +
                    "\" is not one of bezier, bspline, hermite, lagrange, polyline, cardinal, "
                    "kochanek_bartels, natural_cubic, beta_spline");
}

template <int D>
DocumentOf<D> read_curves(const json& root) {
  DocumentOf<D> doc;
  if (const json* u = find(root, "units")) doc.units = Reader{"units"}.string(*u);
  const json& curves = *find(root, "curves");
  for (std::size_t i = 0; i < curves.size(); ++i) {
    const Reader r = Reader{"curves"}.at(i);
    const json& c = curves[i];
    if (!c.is_object()) r.fail(std::string("must be an object, got ") + type_of(c));
    std::string name;
    if (const json* n = find(c, "name")) name = r.at("name").string(*n);
    const std::string kind = r.at("kind").string(require(r, c, "kind"));
    CurveSource<D> source = read_source<D>(r, c, kind);
    try {
      doc.curves.emplace_back(std::move(name), std::move(source));
    } catch (const Error& e) {
      throw within(r.path, e);
    }
  }
  if (const json* w = find(root, "wires")) {
    const Reader rw{"wires"};
    for (std::size_t i = 0; i < rw.array(*w).size(); ++i) {
      const Reader r = rw.at(i);
      const json& wj = (*w)[i];
      if (!wj.is_object()) r.fail(std::string("must be an object, got ") + type_of(wj));
      if (const auto key = unknown_key(wj, {"name", "curves", "reversed", "closed"}))
        r.fail("has \"" + *key + "\", which a wire does not take (it takes name, curves, reversed, closed)");
      Wire wire;
      if (const json* n = find(wj, "name")) wire.name = r.at("name").string(*n);
      const json& refs = require(r, wj, "curves");
      const Reader rc = r.at("curves");
      for (std::size_t j = 0; j < rc.array(refs).size(); ++j) {
        if (refs[j].is_string())
          wire.curves.emplace_back(refs[j].get<std::string>());
        else if (refs[j].is_number_unsigned())
          wire.curves.emplace_back(refs[j].get<std::size_t>());
        else
          rc.at(j).fail(std::string("must be a curve name or a 0-based index, got ") + type_of(refs[j]));
      }
      if (const json* rev = find(wj, "reversed")) {
        const Reader rr = r.at("reversed");
        for (std::size_t j = 0; j < rr.array(*rev).size(); ++j) {
          if (!(*rev)[j].is_boolean()) rr.at(j).fail(std::string("must be true or false, got ") + type_of((*rev)[j]));
          wire.reversed.push_back((*rev)[j].get<bool>());
        }
      }
      if (const json* c = find(wj, "closed")) {
        if (!c->is_boolean()) r.at("closed").fail(std::string("must be true or false, got ") + type_of(*c));
        wire.closed = c->get<bool>();
      }
      doc.wires.push_back(std::move(wire));
    }
    doc.resolve_wires();  // every reference must name a curve
  }
  return doc;
}

Document read_root(const json& root) {
  if (!root.is_object()) throw Error(std::string("the document must be a JSON object, got ") + type_of(root));
  const json* version = find(root, "castel");
  if (!version) throw Error("the document has no \"castel\" version field (expected \"castel\": 1)");
  if (!version->is_number_integer() || version->get<long long>() != 1)
    throw Error("castel " + version->dump() + " is not a document version this castel reads (1)");
  const std::vector<std::string> root_keys{"castel", "units", "curves", "wires"};
  if (const auto key = unknown_key(root, root_keys))
    throw Error("the document has \"" + *key + "\", which castel 1 does not read (it reads " +
                joined(root_keys) + ")");
  const json* curves = find(root, "curves");
  if (!curves) throw Error("the document has no \"curves\"");
  Reader{"curves"}.array(*curves);
  switch (document_dimension(*curves)) {
    case 2: return read_curves<2>(root);
    case 3: return read_curves<3>(root);
    default:
      if (curves->empty()) return DocumentOf<3>{};
      // No well-formed first point: read as 3D so the reader names the point at fault.
      return read_curves<3>(root);
  }
}

// Writing.

template <int D>
json to_json(const std::vector<Vec<D>>& points) {
  json a = json::array();
  for (const auto& p : points) a.push_back(p.c);
  return a;
}

template <int D>
void write_interpolation(json& c, const std::vector<Vec<D>>& points, const std::vector<double>& params,
                         Parametrization p) {
  c["points"] = to_json(points);
  if (!params.empty())
    c["params"] = params;
  else
    c["parametrization"] = to_string(p);
}

template <int D>
json write_curve(const DocumentCurve<D>& curve) {
  json c = json::object();
  if (!curve.name.empty()) c["name"] = curve.name;
  c["kind"] = kind_name(curve.source);
  std::visit(
      [&](const auto& s) {
        using S = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<S, BezierSource<D>>) {
          c["poles"] = to_json(s.poles);
          if (!s.weights.empty()) c["weights"] = s.weights;
        } else if constexpr (std::is_same_v<S, BSplineSource<D>>) {
          c["degree"] = s.degree;
          c["knots"] = s.knots;
          c["poles"] = to_json(s.poles);
          if (!s.weights.empty()) c["weights"] = s.weights;
          c["periodic"] = s.periodic;
        } else if constexpr (std::is_same_v<S, HermiteSource<D>>) {
          write_interpolation<D>(c, s.points, s.params, s.parametrization);
          c["tangents"] = to_json(s.tangents);
        } else if constexpr (std::is_same_v<S, CardinalSource<D>>) {
          c["points"] = to_json(s.points);
          c["tension"] = s.tension;
          c["alpha"] = s.alpha;
          c["closed"] = s.closed;
        } else if constexpr (std::is_same_v<S, KochanekBartelsSource<D>>) {
          c["points"] = to_json(s.points);
          for (auto [key, values] : {std::pair{"tension", &s.tension}, std::pair{"continuity", &s.continuity},
                                     std::pair{"bias", &s.bias}}) {
            if (values->size() == 1)
              c[key] = values->front();
            else if (!values->empty())
              c[key] = *values;
          }
          c["closed"] = s.closed;
        } else if constexpr (std::is_same_v<S, NaturalCubicSource<D>>) {
          write_interpolation<D>(c, s.points, s.params, s.parametrization);
          c["end"] = to_string(s.end);
          if (s.start_tangent) c["start_tangent"] = s.start_tangent->c;
          if (s.end_tangent) c["end_tangent"] = s.end_tangent->c;
        } else if constexpr (std::is_same_v<S, BetaSplineSource<D>>) {
          c["poles"] = to_json(s.poles);
          c["beta1"] = s.beta1;
          c["beta2"] = s.beta2;
          c["closed"] = s.closed;
        } else {
          write_interpolation<D>(c, s.points, s.params, s.parametrization);
        }
      },
      curve.source);
  return c;
}

template <int D>
json write_root(const DocumentOf<D>& doc) {
  json root = json::object();
  root["castel"] = 1;
  root["units"] = doc.units;
  json curves = json::array();
  for (const auto& c : doc.curves) curves.push_back(write_curve(c));
  root["curves"] = std::move(curves);
  if (!doc.wires.empty()) {
    json wires = json::array();
    for (const auto& w : doc.wires) {
      json wj = json::object();
      if (!w.name.empty()) wj["name"] = w.name;
      json refs = json::array();
      for (const auto& ref : w.curves) std::visit([&](const auto& v) { refs.push_back(v); }, ref);
      wj["curves"] = std::move(refs);
      if (std::find(w.reversed.begin(), w.reversed.end(), true) != w.reversed.end())
        wj["reversed"] = w.reversed;
      if (w.closed) wj["closed"] = *w.closed;
      wires.push_back(std::move(wj));
    }
    root["wires"] = std::move(wires);
  }
  return root;
}

// A number that overflows a double (out_of_range.406, "number overflow parsing '1e999'")
// comes without a place: find the quoted token in the text and give its line and column.
std::string place_of_quoted_token(const std::string& text, const std::string& what) {
  if (what.find(" line ") != std::string::npos) return "";
  const auto open = what.find('\'');
  const auto close = open == std::string::npos ? open : what.find('\'', open + 1);
  if (close == std::string::npos || close == open + 1) return "";
  const auto at = text.find(what.substr(open + 1, close - open - 1));
  if (at == std::string::npos) return "";
  const auto line_start = text.rfind('\n', at);
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
  const auto column = line_start == std::string::npos ? at + 1 : at - line_start;
  return " at line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::string malformed_json(const std::string& source, const std::string& text, const std::string& parser_message) {
  std::string what = parser_message;
  const auto tag_end = what.find("] ");
  if (tag_end != std::string::npos) what = what.substr(tag_end + 2);
  return source + ": malformed JSON: " + what + place_of_quoted_token(text, what);
}

void check_document_size(std::uintmax_t bytes, const std::string& source) {
  if (bytes > max_document_bytes)
    throw Error(source + ": " + std::to_string(bytes >> 20) + " MB is more than castel reads as a curve document (" +
                std::to_string(max_document_bytes >> 20) + " MB)");
}

Document read_document(const std::string& text, const std::string& source) {
  check_document_size(text.size(), source);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::exception& e) {
    // nlohmann's message names the byte, line and column; drop its "[json.exception...]" tag.
    throw Error(malformed_json(source, text, e.what()));
  }
  try {
    return read_root(root);
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

Document read_document_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (missing, a directory, or unreadable)");
  std::error_code ec;
  if (const auto size = std::filesystem::file_size(path, ec); !ec) check_document_size(size, path);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path + ": cannot read the file");
  return read_document(text.str(), path);
}

std::string write_document(const Document& document) {
  return std::visit([](const auto& doc) { return write_root(doc).dump(2); }, document) + "\n";
}

}  // namespace castel::json
