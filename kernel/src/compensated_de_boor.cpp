#include "castel/compensated_de_boor.hpp"

#include <algorithm>
#include <array>
#include <cstddef>

#include "castel/bezier.hpp"
#include "castel/double_double.hpp"

namespace castel {

namespace {

template <int M>
using DDVec = std::array<DoubleDouble, M>;

// d[0..k] of the polynomial piece with (homogeneous) poles q: for each order j, de Boor of
// degree p - j on the j-th derivative poles, whose knots are u[j .. 2p-1-j].
template <int M>
std::vector<DDVec<M>> piece_derivatives(int p, std::span<const double> u, std::vector<DDVec<M>> q,
                                        double t, int k) {
  std::vector<DDVec<M>> d(static_cast<std::size_t>(k) + 1);  // zero above the degree
  std::vector<DDVec<M>> r;
  for (int j = 0; j <= std::min(k, p); ++j) {
    const int deg = p - j;  // q[0..deg] are the j-th derivative poles
    r.assign(q.begin(), q.begin() + deg + 1);
    // Knot m of the derivative piece's local knots is u[m + j]; level s, pole i from deg
    // down to s: alpha = (t - v[i-1]) / (v[i+deg-s] - v[i-1]) (The NURBS Book A2.4 / §3.2).
    for (int s = 1; s <= deg; ++s)
      for (int i = deg; i >= s; --i) {
        const double left = u[static_cast<std::size_t>(i - 1 + j)];
        const double right = u[static_cast<std::size_t>(i + deg - s + j)];
        const DoubleDouble alpha = dd::two_sum(t, -left) / dd::two_sum(right, -left);
        auto& a = r[static_cast<std::size_t>(i)];
        const auto& b = r[static_cast<std::size_t>(i - 1)];
        for (int c = 0; c < M; ++c) a[c] = b[c] + alpha * (a[c] - b[c]);
      }
    d[static_cast<std::size_t>(j)] = r[static_cast<std::size_t>(deg)];
    if (j == std::min(k, p)) break;
    // Böhm: P^(j+1)_i = (p - j) (P^(j)_(i+1) - P^(j)_i) / (u_(i+p+1) - u_(i+j+1)), in local
    // indices u[i + p] - u[i + j]; the span lies inside every such interval, so none is 0.
    for (int i = 0; i < deg; ++i) {
      const DoubleDouble f = DoubleDouble(static_cast<double>(deg)) /
                             dd::two_sum(u[static_cast<std::size_t>(i + p)],
                                         -u[static_cast<std::size_t>(i + j)]);
      auto& a = q[static_cast<std::size_t>(i)];
      const auto& b = q[static_cast<std::size_t>(i + 1)];
      for (int c = 0; c < M; ++c) a[c] = f * (b[c] - a[c]);
    }
  }
  return d;
}

}  // namespace

template <int D>
std::vector<Vec<D>> compensated_derivatives(int p, std::span<const double> u,
                                            std::span<const Vec<D>> P,
                                            std::span<const double> w, double t, int k) {
  const auto n = static_cast<std::size_t>(p) + 1;
  std::vector<Vec<D>> out(static_cast<std::size_t>(k) + 1);
  if (w.empty()) {
    std::vector<DDVec<D>> q(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < D; ++c) q[i][c] = P[i][c];
    const auto d = piece_derivatives<D>(p, u, std::move(q), t, k);
    for (std::size_t j = 0; j < d.size(); ++j)
      for (int c = 0; c < D; ++c) out[j][c] = d[j][c].value();
    return out;
  }
  std::vector<DDVec<D + 1>> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < D; ++c) q[i][c] = dd::two_product(w[i], P[i][c]);  // w P, exactly
    q[i][D] = w[i];
  }
  const auto h = piece_derivatives<D + 1>(p, u, std::move(q), t, k);
  // C^(j) = (A^(j) - sum_{i=1..j} C(j,i) w^(i) C^(j-i)) / w (The NURBS Book eq. 4.8).
  std::vector<DDVec<D>> C(h.size());
  for (std::size_t j = 0; j < h.size(); ++j) {
    DDVec<D> v;
    for (int c = 0; c < D; ++c) v[c] = h[j][c];
    for (std::size_t i = 1; i <= j; ++i) {
      const DoubleDouble f =
          DoubleDouble(binomial(static_cast<int>(j), static_cast<int>(i))) * h[i][D];
      for (int c = 0; c < D; ++c) v[c] -= f * C[j - i][c];
    }
    for (int c = 0; c < D; ++c) {
      C[j][c] = v[c] / h[0][D];
      out[j][c] = C[j][c].value();
    }
  }
  return out;
}

template std::vector<Vec<2>> compensated_derivatives<2>(int, std::span<const double>,
                                                        std::span<const Vec<2>>,
                                                        std::span<const double>, double, int);
template std::vector<Vec<3>> compensated_derivatives<3>(int, std::span<const double>,
                                                        std::span<const Vec<3>>,
                                                        std::span<const double>, double, int);

}  // namespace castel
