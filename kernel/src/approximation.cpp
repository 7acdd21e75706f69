#include "castel/approximation.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "castel/collocation.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/interpolation.hpp"
#include "castel/least_squares.hpp"
#include "castel/schoenberg_whitney.hpp"
#include "castel/validation.hpp"

namespace castel {

using detail::none;
using detail::schoenberg_whitney_failure;

template <int D>
FitError fit_error(const BSpline<D>& curve, const std::vector<Vec<D>>& points,
                   const std::vector<double>& params) {
  check_points(points, 0, "points");
  check_parameters(params, points.size());
  const Domain dom = curve.domain();
  FitError e;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!dom.contains(params[i]))
      throw Error(fmt_index("params", i) + " = " + fmt_number(params[i]) +
                  " is outside the curve's domain [" + fmt_number(dom.first) + ", " +
                  fmt_number(dom.last) + "]");
    const double ei = distance(curve.evaluate(params[i]), points[i]);
    e.total += ei;
    if (ei > e.max) {
      e.max = ei;
      e.max_index = i;
    }
  }
  return e;
}

std::vector<double> approximation_knots(const std::vector<double>& t, int degree, int pole_count) {
  const int p = degree, n = pole_count - 1, m = static_cast<int>(t.size()) - 1;
  if (p < 1 || n < p || n >= m)
    throw Error("pole_count = " + std::to_string(pole_count) + " must lie in [degree + 1, " +
                "number of parameters - 1] = [" + std::to_string(p + 1) + ", " +
                std::to_string(m) + "]");
  std::vector<double> u(static_cast<std::size_t>(p) + 1, t.front());
  const double d = static_cast<double>(m + 1) / static_cast<double>(n - p + 1);
  for (int j = 1; j <= n - p; ++j) {
    const double jd = j * d;
    const int i = std::clamp(static_cast<int>(std::floor(jd)), 1, m);
    const double a = jd - i;
    u.push_back((1 - a) * t[static_cast<std::size_t>(i - 1)] + a * t[static_cast<std::size_t>(i)]);
  }
  u.insert(u.end(), static_cast<std::size_t>(p) + 1, t.back());
  return u;
}

template <int D>
BSpline<D> least_squares_with_fixed_ends(const std::vector<Vec<D>>& points,
                                         const std::vector<double>& params, int degree,
                                         const std::vector<double>& knots) {
  const std::size_t p = static_cast<std::size_t>(degree);
  const std::size_t n_poles = knots.size() - p - 1;
  std::vector<Vec<D>> poles(n_poles);
  poles.front() = points.front();
  poles.back() = points.back();
  const BSpline<D> shape(degree, knots, poles);
  if (n_poles <= 2) return shape;
  const std::size_t failure = schoenberg_whitney_failure(knots, p, params);
  if (failure != none)
    throw Error("knots: the least-squares system is singular: basis function " +
                std::to_string(failure) + " (support " + fmt_number(knots[failure]) + " .. " +
                fmt_number(knots[failure + p + 1]) +
                ") is left without a parameter strictly inside its support (Schoenberg-Whitney "
                "condition)");
  // Unknowns P_1 .. P_{n-1}: each row is the collocation row at t_k without the end columns,
  // its right-hand side R_k = Q_k - N_0(t_k) Q_0 - N_n(t_k) Q_m (The NURBS Book eq. 9.63).
  const std::size_t unknowns = n_poles - 2;
  BandedLeastSquares system(unknowns, p + 1, static_cast<std::size_t>(D));
  std::vector<double> values, rhs(static_cast<std::size_t>(D)), basis(p + 1);
  BasisFunctionDerivatives basis_functions(degree, 0);  // one workspace for every row
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const int span = shape.find_span(params[k]);
    basis_functions.evaluate(span, params[k], 0, knots, basis);
    const std::size_t row_first = static_cast<std::size_t>(span) - p;
    Vec<D> r = points[k];
    values.clear();
    std::size_t first = none;
    for (std::size_t j = 0; j <= p; ++j) {
      const std::size_t col = row_first + j;
      if (col == 0) {
        r -= basis[j] * points.front();
      } else if (col == n_poles - 1) {
        r -= basis[j] * points.back();
      } else {
        if (first == none) first = col - 1;
        values.push_back(basis[j]);
      }
    }
    if (values.empty()) continue;
    for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) rhs[c] = r[c];
    system.add_row(first, values, rhs);
  }
  std::vector<std::vector<double>> x;
  try {
    x = system.solve();
  } catch (const Error& e) {
    throw Error(std::string("knots: the least-squares system is singular to working precision (") +
                e.what() + ")");
  }
  for (std::size_t i = 0; i < unknowns; ++i)
    for (std::size_t c = 0; c < static_cast<std::size_t>(D); ++c) poles[i + 1][c] = x[i][c];
  return BSpline<D>(degree, knots, std::move(poles));
}

template <int D>
Fit<D> approximate(const std::vector<Vec<D>>& points, int pole_count,
                   const ApproximationOptions<D>& options) {
  const int p = options.degree;
  check_degree(p);
  check_points_for_degree(points, p, static_cast<std::size_t>(p) + 1, "points");
  if (pole_count < p + 1)
    throw Error("pole_count = " + std::to_string(pole_count) + " must be >= degree + 1 = " +
                std::to_string(p + 1));
  if (static_cast<std::size_t>(pole_count) > points.size())
    throw Error("pole_count = " + std::to_string(pole_count) +
                " must be <= the number of points, " + std::to_string(points.size()));
  std::vector<double> params = interpolation_parameters(points, options.params, options.parametrization);
  if (static_cast<std::size_t>(pole_count) == points.size()) {
    InterpolationOptions<D> io;
    io.degree = p;
    io.params = params;
    return interpolate(points, io);
  }
  std::optional<BSpline<D>> curve;
  try {
    curve = least_squares_with_fixed_ends(points, params, p, approximation_knots(params, p, pole_count));
  } catch (const Error& e) {
    throw Error("pole_count = " + std::to_string(pole_count) + ": " + e.what());
  }
  FitError error = fit_error(*curve, points, params);
  return {std::move(*curve), std::move(params), error};
}

template FitError fit_error<2>(const BSpline<2>&, const std::vector<Vec<2>>&, const std::vector<double>&);
template FitError fit_error<3>(const BSpline<3>&, const std::vector<Vec<3>>&, const std::vector<double>&);
template BSpline<2> least_squares_with_fixed_ends<2>(const std::vector<Vec<2>>&, const std::vector<double>&, int, const std::vector<double>&);
template BSpline<3> least_squares_with_fixed_ends<3>(const std::vector<Vec<3>>&, const std::vector<double>&, int, const std::vector<double>&);
template Fit<2> approximate<2>(const std::vector<Vec<2>>&, int, const ApproximationOptions<2>&);
template Fit<3> approximate<3>(const std::vector<Vec<3>>&, int, const ApproximationOptions<3>&);

}  // namespace castel
