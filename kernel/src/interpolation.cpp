#include "castel/interpolation.hpp"

#include <algorithm>
#include <string>

#include "castel/collocation.hpp"
#include "castel/error.hpp"
#include "castel/least_squares.hpp"
#include "castel/validation.hpp"

namespace castel {

std::vector<double> averaging_knots(const std::vector<double>& t, int degree, bool start_tangent,
                                    bool end_tangent) {
  const std::size_t p = static_cast<std::size_t>(degree);
  const std::size_t n = t.size() - 1;
  // Averaged range [lo, hi]: t_1 .. t_{n-1}, widened by one end per prescribed derivative.
  const std::size_t lo = start_tangent ? 0 : 1;
  const std::size_t hi = end_tangent ? n : n - 1;
  std::vector<double> u(p + 1, t.front());
  for (std::size_t j = lo; j + p <= hi + 1; ++j) {
    double s = 0;
    for (std::size_t i = j; i < j + p; ++i) s += t[i];
    u.push_back(s / static_cast<double>(p));
  }
  u.insert(u.end(), p + 1, t.back());
  return u;
}

template <int D>
Fit<D> interpolate(const std::vector<Vec<D>>& points, const InterpolationOptions<D>& options) {
  const int p = options.degree;
  check_degree(p);
  const bool has_start = options.start_tangent.has_value();
  const bool has_end = options.end_tangent.has_value();
  const std::size_t k = (has_start ? 1u : 0u) + (has_end ? 1u : 0u);
  if (k > 0 && p < 2)
    throw Error(std::string(has_start ? "start_tangent" : "end_tangent") +
                ": degree 1 interpolation cannot prescribe end tangents (degree >= 2 is needed)");
  if (has_start) check_finite(*options.start_tangent, "start_tangent");
  if (has_end) check_finite(*options.end_tangent, "end_tangent");
  const std::size_t needed = std::max<std::size_t>(2, static_cast<std::size_t>(p) + 1 - k);
  check_points_for_degree(points, p, needed, "points");
  std::vector<double> params =
      interpolation_parameters(points, options.params, options.parametrization);

  std::vector<double> knots = averaging_knots(params, p, has_start, has_end);
  const std::size_t n_poles = points.size() + k;
  const BSpline<D> shape(p, knots, std::vector<Vec<D>>(n_poles));

  // Rows in the order of The NURBS Book §9.2.2: Q_0, [D_0], Q_1 .. Q_{n-1}, [D_n], Q_n; the
  // right-hand sides row by row in one array.
  constexpr auto dim = static_cast<std::size_t>(D);
  CollocationRows rows(p, k > 0 ? 1 : 0, n_poles);
  std::vector<double> x;
  x.reserve(n_poles * dim);
  auto add_row = [&](double t, int derivative, const Vec<D>& value) {
    rows.add(shape, t, derivative);
    x.insert(x.end(), value.c.begin(), value.c.end());
  };
  const std::size_t n = points.size() - 1;
  for (std::size_t i = 0; i <= n; ++i) {
    if (i == n && has_end) add_row(params[n], 1, *options.end_tangent);
    add_row(params[i], 0, points[i]);
    if (i == 0 && has_start) add_row(params[0], 1, *options.start_tangent);
  }
  try {
    BandedMatrix a = collocation_matrix(rows, n_poles);
    solve_banded_in_place(a, x, dim);
  } catch (const Error& e) {
    // The exact system is nonsingular for increasing params and averaged knots
    // (Schoenberg-Whitney), so only rounding of very uneven spacing gets here.
    throw Error(std::string("params: their spacing is too uneven, the interpolation system is "
                            "singular to working precision (") + e.what() + ")");
  }
  std::vector<Vec<D>> poles(n_poles);
  for (std::size_t i = 0; i < n_poles; ++i)
    for (std::size_t c = 0; c < dim; ++c) poles[i][c] = x[i * dim + c];
  // The interpolation conditions hold exactly at the ends: pin them against rounding.
  poles.front() = points.front();
  poles.back() = points.back();
  BSpline<D> curve(p, std::move(knots), std::move(poles));
  FitError error = fit_error(curve, points, params);
  return {std::move(curve), std::move(params), error};
}

template Fit<2> interpolate<2>(const std::vector<Vec<2>>&, const InterpolationOptions<2>&);
template Fit<3> interpolate<3>(const std::vector<Vec<3>>&, const InterpolationOptions<3>&);

}  // namespace castel
