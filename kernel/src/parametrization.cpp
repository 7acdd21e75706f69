#include "castel/parametrization.hpp"

#include <cmath>
#include <string>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

Parametrization parse_parametrization(const std::string& name) {
  if (name == "uniform") return Parametrization::uniform;
  if (name == "chord") return Parametrization::chord;
  if (name == "centripetal") return Parametrization::centripetal;
  throw Error("parametrization '" + name + "' is not one of uniform, chord, centripetal");
}

const char* to_string(Parametrization p) {
  switch (p) {
    case Parametrization::uniform: return "uniform";
    case Parametrization::chord: return "chord";
    case Parametrization::centripetal: return "centripetal";
  }
  return "uniform";
}

template <int D>
std::vector<double> parametrize(const std::vector<Vec<D>>& points, Parametrization p) {
  std::vector<double> t(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) {
    double step = 1.0;
    if (p != Parametrization::uniform) {
      const double d = distance(points[i], points[i - 1]);
      if (!(d > 0))
        throw Error(fmt_index("points", i) + " coincides with " + fmt_index("points", i - 1) +
                    ": " + to_string(p) + " parametrization needs distinct consecutive points");
      step = p == Parametrization::chord ? d : std::sqrt(d);
    }
    t[i] = t[i - 1] + step;
  }
  return t;
}

void check_parameters(const std::vector<double>& params, std::size_t point_count,
                      const char* what) {
  if (params.size() != point_count)
    throw Error(std::string(what) + ": " + std::to_string(point_count) +
                " values are needed, one per point, got " + std::to_string(params.size()));
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (!std::isfinite(params[i])) throw Error(fmt_index(what, i) + " is " + fmt_number(params[i]));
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
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int j = 0; j < D; ++j)
      if (!std::isfinite(points[i][j]))
        throw Error(fmt_index(what, i) + "[" + std::to_string(j) + "] is " +
                    fmt_number(points[i][j]));
}

template std::vector<double> parametrize<2>(const std::vector<Vec<2>>&, Parametrization);
template std::vector<double> parametrize<3>(const std::vector<Vec<3>>&, Parametrization);
template void check_points<2>(const std::vector<Vec<2>>&, std::size_t, const char*);
template void check_points<3>(const std::vector<Vec<3>>&, std::size_t, const char*);

}  // namespace castel
