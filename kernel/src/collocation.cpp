#include "castel/collocation.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "castel/error.hpp"

namespace castel {

BasisFunctionDerivatives::BasisFunctionDerivatives(int degree, int max_derivative)
    : p_(degree),
      max_derivative_(max_derivative),
      ndu_((static_cast<std::size_t>(degree) + 1) * (static_cast<std::size_t>(degree) + 1)),
      a_(2 * (static_cast<std::size_t>(degree) + 1)),
      ders_((static_cast<std::size_t>(std::max(max_derivative, 0)) + 1) * (static_cast<std::size_t>(degree) + 1)),
      left_(static_cast<std::size_t>(degree) + 1),
      right_(static_cast<std::size_t>(degree) + 1) {
  if (degree < 1 || max_derivative < 0)
    throw Error("BasisFunctionDerivatives: degree " + std::to_string(degree) +
                " must be >= 1 and max_derivative " + std::to_string(max_derivative) + " >= 0");
}

void BasisFunctionDerivatives::triangle(int span, double t, const std::vector<double>& u) {
  // The NURBS Book A2.3: ndu(j, r) at ndu_[j W + r] holds the basis functions (upper
  // triangle) and the knot differences (lower triangle).
  const auto P = static_cast<std::size_t>(p_), W = P + 1;
  const auto i = static_cast<std::size_t>(span);
  double* ndu = ndu_.data();
  ndu[0] = 1.0;
  for (std::size_t j = 1; j <= P; ++j) {
    left_[j] = t - u[i + 1 - j];
    right_[j] = u[i + j] - t;
    double saved = 0.0;
    for (std::size_t r = 0; r < j; ++r) {
      ndu[j * W + r] = right_[r + 1] + left_[j - r];
      const double temp = ndu[r * W + j - 1] / ndu[j * W + r];
      ndu[r * W + j] = saved + right_[r + 1] * temp;
      saved = left_[j - r] * temp;
    }
    ndu[j * W + j] = saved;
  }
}

void BasisFunctionDerivatives::check(int k, std::size_t values, std::size_t rows) const {
  const auto W = static_cast<std::size_t>(p_) + 1;
  if (k < 0 || k > max_derivative_ || values != rows * W)
    throw Error("BasisFunctionDerivatives: derivative " + std::to_string(k) + " outside 0 .. " +
                std::to_string(max_derivative_) + " or " + std::to_string(values) +
                " values for degree " + std::to_string(p_));
}

void BasisFunctionDerivatives::all(int span, double t, int k, const std::vector<double>& u,
                                   std::span<double> out) {
  check(k, out.size(), static_cast<std::size_t>(k) + 1);
  triangle(span, t, u);
  const int p = p_;
  const auto P = static_cast<std::size_t>(p), W = P + 1;
  auto at = [&](int row, int col) { return ndu_[static_cast<std::size_t>(row) * W + static_cast<std::size_t>(col)]; };
  auto der = [&](int order, int r) -> double& {
    return out[static_cast<std::size_t>(order) * W + static_cast<std::size_t>(r)];
  };
  std::fill(out.begin(), out.end(), 0.0);
  for (std::size_t j = 0; j <= P; ++j) out[j] = ndu_[j * W + P];
  const int kmax = std::min(k, p);
  double* a[2] = {a_.data(), a_.data() + W};
  for (int r = 0; r <= p; ++r) {
    std::size_t s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int kk = 1; kk <= kmax; ++kk) {
      double d = 0.0;
      const int rk = r - kk, pk = p - kk;
      if (r >= kk) {
        a[s2][0] = a[s1][0] / at(pk + 1, rk);
        d = a[s2][0] * at(rk, pk);
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? kk - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        const auto J = static_cast<std::size_t>(j);
        a[s2][J] = (a[s1][J] - a[s1][J - 1]) / at(pk + 1, rk + j);
        d += a[s2][J] * at(rk + j, pk);
      }
      if (r <= pk) {
        const auto K = static_cast<std::size_t>(kk);
        a[s2][K] = -a[s1][K - 1] / at(pk + 1, r);
        d += a[s2][K] * at(r, pk);
      }
      der(kk, r) = d;
      std::swap(s1, s2);
    }
  }
  double factor = p;
  for (int kk = 1; kk <= kmax; ++kk) {
    for (int r = 0; r <= p; ++r) der(kk, r) *= factor;
    factor *= static_cast<double>(p - kk);
  }
}

void BasisFunctionDerivatives::evaluate(int span, double t, int k, const std::vector<double>& u,
                                        std::span<double> out) {
  check(k, out.size(), 1);
  const auto W = static_cast<std::size_t>(p_) + 1;
  if (k == 0) {  // the basis functions alone: A2.2's triangle
    triangle(span, t, u);
    for (std::size_t j = 0; j < W; ++j) out[j] = ndu_[j * W + W - 1];
    return;
  }
  all(span, t, k, u, std::span<double>(ders_.data(), (static_cast<std::size_t>(k) + 1) * W));
  std::copy_n(ders_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(k) * W), W, out.begin());
}

CollocationRows::CollocationRows(int degree, int max_derivative, std::size_t expected_rows)
    : width_(static_cast<std::size_t>(degree) + 1), basis_(degree, max_derivative) {
  first_.reserve(expected_rows);
  values_.reserve(expected_rows * width_);
}

template <int D>
void CollocationRows::add(const BSpline<D>& shape, double t, int derivative, Side side) {
  if (shape.degree() != basis_.degree())
    throw Error("CollocationRows: a degree " + std::to_string(shape.degree()) +
                " shape for rows of degree " + std::to_string(basis_.degree()));
  const int span = shape.find_span(t, side);
  values_.resize(values_.size() + width_);
  basis_.evaluate(span, t, derivative, shape.knots(),
                  std::span<double>(values_.data() + values_.size() - width_, width_));
  first_.push_back(static_cast<std::size_t>(span - shape.degree()));
}

template <int D>
CollocationRow collocation_row(const BSpline<D>& shape, double t, int derivative, Side side) {
  CollocationRows one(shape.degree(), derivative, 1);
  one.add(shape, t, derivative, side);
  const auto values = one.values(0);
  return {one.first(0), std::vector<double>(values.begin(), values.end())};
}

namespace {

// Rows given by first(i) and values(i), whatever their storage.
template <class First, class Values>
BandedMatrix banded_collocation(std::size_t count, First first, Values values, std::size_t unknowns,
                                const std::vector<std::size_t>& row_order,
                                const std::vector<std::size_t>& column_order) {
  if (count != unknowns)
    throw Error("collocation_matrix: " + std::to_string(count) + " rows for " +
                std::to_string(unknowns) + " unknowns");
  auto row_at = [&](std::size_t i) { return row_order.empty() ? i : row_order[i]; };
  auto column_at = [&](std::size_t j) {
    return column_order.empty() ? j % unknowns : column_order[j % unknowns];
  };
  std::size_t lower = 0, upper = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = values(i);
    for (std::size_t r = 0; r < v.size(); ++r) {
      if (v[r] == 0) continue;
      const std::size_t row = row_at(i), column = column_at(first(i) + r);
      lower = std::max(lower, row > column ? row - column : 0);
      upper = std::max(upper, column > row ? column - row : 0);
    }
  }
  BandedMatrix a(unknowns, lower, upper);
  for (std::size_t i = 0; i < count; ++i) {
    const auto v = values(i);
    for (std::size_t r = 0; r < v.size(); ++r)
      if (v[r] != 0) a.at(row_at(i), column_at(first(i) + r)) += v[r];
  }
  return a;
}

}  // namespace

BandedMatrix collocation_matrix(const std::vector<CollocationRow>& rows, std::size_t unknowns,
                                const std::vector<std::size_t>& row_order,
                                const std::vector<std::size_t>& column_order) {
  return banded_collocation(
      rows.size(), [&](std::size_t i) { return rows[i].first; },
      [&](std::size_t i) { return std::span<const double>(rows[i].values); }, unknowns, row_order,
      column_order);
}

BandedMatrix collocation_matrix(const CollocationRows& rows, std::size_t unknowns,
                                const std::vector<std::size_t>& row_order,
                                const std::vector<std::size_t>& column_order) {
  return banded_collocation(
      rows.size(), [&](std::size_t i) { return rows.first(i); },
      [&](std::size_t i) { return rows.values(i); }, unknowns, row_order, column_order);
}

template void CollocationRows::add<2>(const BSpline<2>&, double, int, Side);
template void CollocationRows::add<3>(const BSpline<3>&, double, int, Side);
template CollocationRow collocation_row<2>(const BSpline<2>&, double, int, Side);
template CollocationRow collocation_row<3>(const BSpline<3>&, double, int, Side);

}  // namespace castel
