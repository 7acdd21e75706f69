// The POINTS argument of `castel fit`: points in CSV or JSON, 2D or 3D, optionally with
// their parameters.
#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

#include "castel/vec.hpp"

namespace castel::cli {

template <int D>
struct PointSet {
  std::vector<Vec<D>> points;
  std::vector<double> params;  // empty unless the file gives them
};

/// The largest points file `castel fit` reads: 256 MiB, as a curve document (about 4 10^6
/// points of CSV); larger files are refused before they are read.
inline constexpr std::uintmax_t max_points_file_bytes = std::uintmax_t{256} << 20;

/// CSV: one point per line, 2 or 3 numbers separated by commas; an optional header line
/// names the columns (x, y, z, and t for the parameters); blank lines and lines starting
/// with '#' are skipped. JSON: [[x, y], ...] or {"points": [...], "params": [...]}.
std::variant<PointSet<2>, PointSet<3>> read_points(const std::string& path);

}  // namespace castel::cli
