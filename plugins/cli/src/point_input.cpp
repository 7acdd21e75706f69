#include "point_input.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/json/document_json.hpp"

namespace castel::cli {

namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// Fields split at commas, or at runs of blanks when the line has no comma.
std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  if (line.find(',') != std::string::npos) {
    std::stringstream in(line);
    for (std::string field; std::getline(in, field, ',');) out.push_back(trim(field));
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
  }
  std::stringstream in(line);
  for (std::string field; in >> field;) out.push_back(field);
  return out;
}

enum class Parsed { ok, not_a_number, out_of_range };

Parsed parse_double(std::string s, double& x) {
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, x);
  if (s.empty() || r.ptr != end) return Parsed::not_a_number;
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  return r.ec == std::errc() ? Parsed::ok : Parsed::not_a_number;
}

// The header's columns: which field holds t, x, y, z.
struct Columns {
  int t = -1;
  std::vector<int> xyz;  // fields of x, y (and z)
};

Columns header_columns(const std::string& where, const std::vector<std::string>& header) {
  int slot[4] = {-1, -1, -1, -1};  // t, x, y, z
  for (std::size_t j = 0; j < header.size(); ++j) {
    std::string name = header[j];
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
    const auto k = std::string("txyz").find(name);
    if (name.size() != 1 || k == std::string::npos)
      throw Error(where + ": header column '" + header[j] + "' is not one of t, x, y, z; rename it, or remove the column");
    if (slot[k] >= 0) throw Error(where + ": header names column '" + name + "' twice; keep one of them");
    slot[k] = static_cast<int>(j);
  }
  if (slot[1] < 0 || slot[2] < 0) throw Error(where + ": the header must name columns x and y; add them (t, x, y[, z], in any order)");
  Columns c;
  c.t = slot[0];
  for (int k = 1; k <= 3; ++k)
    if (slot[k] >= 0) c.xyz.push_back(slot[k]);
  return c;
}

template <int D>
PointSet<D> from_rows(const std::vector<std::vector<double>>& rows, const Columns& c) {
  PointSet<D> set;
  for (const auto& row : rows) {
    Vec<D> p;
    for (int j = 0; j < D; ++j) p[j] = row[static_cast<std::size_t>(c.xyz[static_cast<std::size_t>(j)])];
    set.points.push_back(p);
    if (c.t >= 0) set.params.push_back(row[static_cast<std::size_t>(c.t)]);
  }
  return set;
}

std::variant<PointSet<2>, PointSet<3>> read_csv(const std::string& path, std::istream& in) {
  std::vector<std::vector<double>> rows;
  std::vector<int> row_lines;
  std::size_t columns = 0;
  std::string columns_from;  // "the header" or "line N"
  Columns names;
  bool have_header = false;
  int line_number = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 BOM
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(line_number);
    const auto fields = split_fields(line);
    std::vector<double> row(fields.size());
    bool numeric = true;
    for (std::size_t j = 0; j < fields.size(); ++j) {
      const Parsed p = parse_double(fields[j], row[j]);
      if (p == Parsed::out_of_range)
        throw Error(where + ": value " + std::to_string(j + 1) + " '" + fields[j] +
                    "' is out of the range of double; scale the points");
      numeric = numeric && p == Parsed::ok;
    }
    if (!numeric) {
      if (rows.empty() && !have_header) {
        names = header_columns(where, fields);
        have_header = true;
        columns = fields.size();
        columns_from = "the header";
        continue;
      }
      throw Error(where + ": '" + line + "' is not a row of numbers; remove it (only the first line may be a header)");
    }
    if (columns == 0) {
      columns = row.size();
      columns_from = "line " + std::to_string(line_number);
    }
    if (row.size() != columns)
      throw Error(where + ": " + std::to_string(row.size()) + " values, but " + columns_from +
                  " has " + std::to_string(columns) + "; give every row as many values");
    for (std::size_t j = 0; j < row.size(); ++j)
      if (!std::isfinite(row[j]))
        throw Error(where + ": value " + std::to_string(j + 1) + " is " + fmt_number(row[j]));
    if (have_header && names.t >= 0 && !rows.empty()) {
      const double t = row[static_cast<std::size_t>(names.t)];
      const double before = rows.back()[static_cast<std::size_t>(names.t)];
      if (!(t > before))
        throw Error(where + ": t = " + fmt_number(t) + " must be greater than t = " + fmt_number(before) +
                    " on line " + std::to_string(row_lines.back()) + " (parameters increase); sort the rows by t, or remove the t column");
    }
    rows.push_back(std::move(row));
    row_lines.push_back(line_number);
  }
  if (rows.empty()) throw Error(path + ": no points; give one x,y[,z] row per point");
  if (!have_header)
    for (int j = 0; j < static_cast<int>(columns); ++j) names.xyz.push_back(j);
  if (names.xyz.size() == 2) return from_rows<2>(rows, names);
  if (names.xyz.size() == 3) return from_rows<3>(rows, names);
  throw Error(path + ": points have " + std::to_string(names.xyz.size()) +
              " coordinates; castel fits 2D or 3D points");
}

template <int D>
PointSet<D> from_json(const std::string& path, const nlohmann::json& points, const nlohmann::json* params) {
  PointSet<D> set;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& p = points[i];
    const std::string where = path + ": points[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() != static_cast<std::size_t>(D))
      throw Error(where + " must be an array of " + std::to_string(D) + " numbers like points[0]; give every point as many coordinates");
    Vec<D> v;
    for (int j = 0; j < D; ++j) {
      const auto& x = p[static_cast<std::size_t>(j)];
      if (!x.is_number()) throw Error(where + "[" + std::to_string(j) + "] must be a number; NaN and Infinity are not JSON");
      v[j] = x.get<double>();
    }
    set.points.push_back(v);
  }
  if (params) {
    if (!params->is_array()) throw Error(path + ": params must be an array of numbers");
    for (std::size_t i = 0; i < params->size(); ++i) {
      if (!(*params)[i].is_number()) throw Error(path + ": params[" + std::to_string(i) + "] must be a number");
      set.params.push_back((*params)[i].get<double>());
    }
  }
  return set;
}

std::variant<PointSet<2>, PointSet<3>> read_json(const std::string& path, std::istream& in) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(json::malformed_json(path, text, e.what()));
  }
  const nlohmann::json* points = &root;
  const nlohmann::json* params = nullptr;
  if (root.is_object()) {
    const auto p = root.find("points");
    if (p == root.end()) throw Error(path + ": the object has no \"points\"; give {\"points\": [[x, y], ...]} (a curve document goes to castel eval, not fit)");
    points = &*p;
    const auto t = root.find("params");
    if (t != root.end()) params = &*t;
  }
  if (!points->is_array() || points->empty())
    throw Error(path + ": points must be a non-empty array of [x, y] or [x, y, z]");
  const auto& first = (*points)[0];
  const std::size_t dim = first.is_array() ? first.size() : 0;
  if (dim == 2) return from_json<2>(path, *points, params);
  if (dim == 3) return from_json<3>(path, *points, params);
  throw Error(path + ": points[0] must be [x, y] or [x, y, z]");
}

}  // namespace

std::variant<PointSet<2>, PointSet<3>> read_points(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open the file (missing, a directory, or unreadable)");
  std::error_code failed;
  const std::uintmax_t bytes = std::filesystem::file_size(path, failed);
  if (!failed && bytes > max_points_file_bytes)
    throw Error(path + ": " + std::to_string(bytes >> 20) + " MB is more than castel fit reads (" +
                std::to_string(max_points_file_bytes >> 20) + " MB)");
  const auto dot = path.find_last_of('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".json") return read_json(path, in);
  if (ext == ".csv" || ext == ".txt") return read_csv(path, in);
  throw Error(path + ": unknown points file type '" + ext + "': castel fit reads .csv, .txt or .json; name the file with one of those extensions if it is one");
}

}  // namespace castel::cli
