#include "castel/validation.hpp"

#include <cmath>
#include <string>

#include "castel/error.hpp"
#include "castel/limits.hpp"
#include "castel/format.hpp"

namespace castel {

void check_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw Error(what + " is " + fmt_number(x));
}

template <int D>
void check_finite(const Vec<D>& p, const std::string& what) {
  for (std::size_t j = 0; j < static_cast<std::size_t>(D); ++j)
    if (!std::isfinite(p[j])) check_finite(p[j], fmt_index(what, j));  // formatted only for the message
}

void check_parameters(const std::vector<double>& params, std::size_t point_count,
                      const char* what) {
  if (params.size() != point_count)
    throw Error(std::string(what) + ": " + std::to_string(point_count) +
                " values are needed, one per point, got " + std::to_string(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) {
    // The name is formatted only for the message, as in check_points.
    if (!std::isfinite(params[i])) check_finite(params[i], fmt_index(what, i));
    if (i > 0 && !(params[i] > params[i - 1]))
      throw Error(std::string(what) + " must be strictly increasing: " + fmt_index(what, i) +
                  " = " + fmt_number(params[i]) + " <= " + fmt_index(what, i - 1) + " = " +
                  fmt_number(params[i - 1]));
  }
}

template <int D>
void check_points(const std::vector<Vec<D>>& points, std::size_t min_count, const char* what) {
  if (points.size() < min_count)
    throw Error(std::string(what) + ": at least " + std::to_string(min_count) +
                " are needed, got " + std::to_string(points.size()));
  // The name is formatted only for the message: construction checks every pole.
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_finite(points[i])) check_finite(points[i], fmt_index(what, i));
}

template <int D>
void check_points_for_degree(const std::vector<Vec<D>>& points, int degree, std::size_t min_count,
                             const char* what) {
  if (points.size() < min_count)
    throw Error(std::string(what) + ": degree " + std::to_string(degree) + " needs at least " +
                std::to_string(min_count) + ", got " + std::to_string(points.size()));
  check_points(points, min_count, what);
}

template <int D>
void check_open_polygon(const std::vector<Vec<D>>& points, const char* what) {
  if (points.size() > 1 && points.back() == points.front())
    throw Error(std::string(what) + ": a closed curve takes each point once, but " +
                fmt_index(what, points.size() - 1) + " repeats " + fmt_index(what, 0) +
                "; leave the closing point out");
}

void check_degree(int degree) {
  if (degree < 1) throw Error("degree = " + std::to_string(degree) + " must be >= 1");
  if (degree > max_degree)
    throw Error("degree = " + std::to_string(degree) + " exceeds castel's largest degree, " +
                std::to_string(max_degree) + " (OCCT's too)");
}

void check_pole_count(std::size_t count, const char* what) {
  if (count > max_poles)
    throw Error(std::string(what) + ": " + std::to_string(count) + " exceed castel's limit of " +
                std::to_string(max_poles) + " per curve");
}

void check_weights(const std::vector<double>& weights, std::size_t count) {
  if (weights.empty()) return;
  if (weights.size() != count)
    throw Error("weights: " + std::to_string(count) + " are needed, one per pole, got " +
                std::to_string(weights.size()));
  for (std::size_t i = 0; i < weights.size(); ++i)
    if (!std::isfinite(weights[i]) || !(weights[i] > 0))
      throw Error(fmt_index("weights", i) + " = " + fmt_number(weights[i]) +
                  " must be finite and > 0");
    else if (weights[i] < min_weight || weights[i] > max_weight)
      throw Error(fmt_index("weights", i) + " = " + fmt_number(weights[i]) +
                  " is outside castel's range [1e-100, 1e100]; scale every weight by one factor, which leaves "
                  "the curve unchanged");
}

template void check_finite<2>(const Vec<2>&, const std::string&);
template void check_finite<3>(const Vec<3>&, const std::string&);
template void check_points<2>(const std::vector<Vec<2>>&, std::size_t, const char*);
template void check_points<3>(const std::vector<Vec<3>>&, std::size_t, const char*);
template void check_open_polygon<2>(const std::vector<Vec<2>>&, const char*);
template void check_open_polygon<3>(const std::vector<Vec<3>>&, const char*);
template void check_points_for_degree<2>(const std::vector<Vec<2>>&, int, std::size_t, const char*);
template void check_points_for_degree<3>(const std::vector<Vec<3>>&, int, std::size_t, const char*);

}  // namespace castel
