#include "castel/compensated_de_boor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/double_double.hpp"

namespace castel {

namespace {

// A value carried with its rounding error, v + e (Graillat, Langlois and Louvet 2009,
// "Algorithms for accurate, validated and fast polynomial evaluation": the compensated de
// Casteljau scheme): every step computes its own error exactly with TwoSum and TwoProd and
// the errors are propagated through the same affine steps in plain arithmetic, a second-order
// term. The sum v + e is then as accurate as a computation in twice the precision.
template <int M>
struct Node {
  std::array<double, M> v, e;  // left uninitialised in Scratch: every use assigns first
};

// n items on the stack for the degrees CAD uses (up to 25, OCCT's largest), on the heap beyond.
template <class T>
class Scratch {
 public:
  explicit Scratch(std::size_t n) {
    if (n > small_.size()) big_.resize(n);
    data_ = n > small_.size() ? big_.data() : small_.data();
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  T& operator[](std::size_t i) { return data_[i]; }

 private:
  std::array<T, 26> small_;
  std::vector<T> big_;
  T* data_;
};

// x / y for y = b - a, to double-double: the quotient and its remainder's correction.
DoubleDouble ratio(DoubleDouble x, double b, double a) {
  const DoubleDouble y = dd::two_sum(b, -a);
  const double q = x.hi / y.hi;
  const DoubleDouble qy = dd::two_product(q, y.hi);
  const double r = (x.hi - qy.hi) - qy.lo;  // x.hi - q y.hi, exact
  return {q, (r + x.lo - q * y.lo) / y.hi};
}

// a <- b + alpha (a - b), a de Boor step. The errors go through the same step written
// (1 - alpha) b.e + alpha (a.e + d.lo): at alpha = 1 that is a.e + d.lo exactly, where
// b.e + (a.e - b.e + d.lo) lost a.e + d.lo against a much larger b.e (weights 1, 1e40, 1
// gave the wrong end point).
template <int M>
void affine_step(Node<M>& a, const Node<M>& b, const DoubleDouble& alpha) {
  const double beta = 1.0 - alpha.hi;
  for (int c = 0; c < M; ++c) {
    const DoubleDouble d = dd::two_sum(a.v[c], -b.v[c]);
    const DoubleDouble m = dd::two_product(alpha.hi, d.hi);
    const DoubleDouble s = dd::two_sum(b.v[c], m.hi);
    a.e[c] = beta * b.e[c] + alpha.hi * (a.e[c] + d.lo) + alpha.lo * d.hi + m.lo + s.lo;
    a.v[c] = s.hi;
  }
}

// a <- f (b - a), a step of Böhm's differences.
template <int M>
void difference_step(Node<M>& a, const Node<M>& b, const DoubleDouble& f) {
  for (int c = 0; c < M; ++c) {
    const DoubleDouble d = dd::two_sum(b.v[c], -a.v[c]);
    const DoubleDouble m = dd::two_product(f.hi, d.hi);
    a.e[c] = f.hi * (b.e[c] - a.e[c] + d.lo) + f.lo * d.hi + m.lo;
    a.v[c] = m.hi;
  }
}

// h[0..k] of the piece with poles q[0..p]: for each order j, de Boor of degree p - j on the
// j-th derivative poles, whose knots are u[j .. 2p-1-j]; orders above p are 0. Empty u
// stands for a Bézier piece's p zeros and p ones: every alpha is t, every knot interval 1.
template <int M>
void piece_derivatives(int p, std::span<const double> u, Scratch<Node<M>>& q, double t, std::span<Node<M>> h) {
  const bool bezier = u.empty();
  const int k = static_cast<int>(h.size()) - 1;
  Scratch<Node<M>> r(static_cast<std::size_t>(p) + 1);
  for (auto& x : h) x = Node<M>{{}, {}};
  for (int j = 0; j <= std::min(k, p); ++j) {
    const int deg = p - j;
    if (j == 0 && bezier && (t == 0 || t == 1)) {
      // A Bézier curve at t = 0 or 1 is its end pole, (w P, w) exactly, as BSpline::evaluate
      // is at a clamped end, whatever the other poles and weights: the triangle's error terms
      // are plain sums, which a pole 1e40 times heavier than the end one leaves inexact.
      h[0] = q[t == 0 ? 0 : static_cast<std::size_t>(p)];
    } else {
      for (int i = 0; i <= deg; ++i) r[static_cast<std::size_t>(i)] = q[static_cast<std::size_t>(i)];
      // Knot m of the derivative piece is u[m + j]; level s, pole i from deg down to s:
      // alpha = (t - v[i-1]) / (v[i+deg-s] - v[i-1]) (The NURBS Book §3.2).
      for (int s = 1; s <= deg; ++s)
        for (int i = deg; i >= s; --i) {
          DoubleDouble alpha(t);
          if (!bezier) {
            const double left = u[static_cast<std::size_t>(i - 1 + j)];
            alpha = ratio(dd::two_sum(t, -left), u[static_cast<std::size_t>(i + deg - s + j)], left);
          }
          affine_step(r[static_cast<std::size_t>(i)], r[static_cast<std::size_t>(i - 1)], alpha);
        }
      h[static_cast<std::size_t>(j)] = r[static_cast<std::size_t>(deg)];
    }
    if (j == std::min(k, p)) break;
    // Böhm: P^(j+1)_i = (p - j) (P^(j)_(i+1) - P^(j)_i) / (u_(i+p+1) - u_(i+j+1)), in local
    // indices u[i + p] - u[i + j]; the span lies inside every such interval, so none is 0.
    for (int i = 0; i < deg; ++i)
      difference_step(q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i) + 1],
                      bezier ? DoubleDouble(static_cast<double>(deg))
                             : ratio(DoubleDouble(static_cast<double>(deg)), u[static_cast<std::size_t>(i + p)],
                                     u[static_cast<std::size_t>(i + j)]));
  }
}

template <int D>
void store(Vec<D>& out, int c, const DoubleDouble& x) {
  out[static_cast<std::size_t>(c)] = x.hi;  // the nearest double to hi + lo: one rounding
}
template <int D>
void store(DoubleDoubleVec<D>& out, int c, const DoubleDouble& x) {
  out[static_cast<std::size_t>(c)] = x;
}

// e such that 2^-e brings `largest` near 1 when it lies outside [2^-500, 2^500], else 0.
// Poles and weights are scaled by 2^-e, exactly, so that neither the triangle's differences
// and products nor Dekker's halves (exact below 2^995) overflow or go subnormal; the results
// are scaled back, exactly unless they overflow themselves.
int scale_exponent(double largest) {
  return largest > 0x1p500 || (largest > 0 && largest < 0x1p-500) ? std::ilogb(largest) : 0;
}

// x 2^e; e is 0 for every curve of ordinary size, and ldexp is a library call, so it is
// skipped then (evaluation's hot path).
double scaled(double x, int e) { return e == 0 ? x : std::ldexp(x, e); }
DoubleDouble scaled(const DoubleDouble& x, int e) { return {scaled(x.hi, e), scaled(x.lo, e)}; }

template <int D, class Out>
void piece(int p, std::span<const double> u, std::span<const Vec<D>> P,
           std::span<const double> w, double t, std::span<Out> out) {
  const auto n = static_cast<std::size_t>(p) + 1;
  // One exponent per coordinate, which the triangle never mixes: a huge x must not push a
  // small z into the subnormals.
  std::array<double, D> largest{};
  for (std::size_t i = 0; i < n; ++i)  // std::max, not max_abs's fmax: a library call here
    for (int c = 0; c < D; ++c) largest[c] = std::max(largest[c], std::fabs(P[i][c]));
  std::array<int, D> e;
  for (int c = 0; c < D; ++c) e[c] = scale_exponent(largest[c]);
  if (w.empty()) {
    Scratch<Node<D>> q(n);
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < D; ++c) q[i].v[c] = scaled(P[i][c], -e[c]), q[i].e[c] = 0;
    Scratch<Node<D>> h(out.size());
    piece_derivatives<D>(p, u, q, t, std::span(&h[0], out.size()));
    for (std::size_t j = 0; j < out.size(); ++j)
      for (int c = 0; c < D; ++c) store<D>(out[j], c, scaled(dd::two_sum(h[j].v[c], h[j].e[c]), e[c]));
    return;
  }
  double heaviest = 0;
  for (std::size_t i = 0; i < n; ++i) heaviest = std::max(heaviest, w[i]);
  const int ew = scale_exponent(heaviest);  // a common factor of the weights changes nothing
  Scratch<Node<D + 1>> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double wi = scaled(w[i], -ew);
    for (int c = 0; c < D; ++c) {
      const DoubleDouble wp = dd::two_product(wi, scaled(P[i][c], -e[c]));  // w P, exactly
      q[i].v[c] = wp.hi;
      q[i].e[c] = wp.lo;
    }
    q[i].v[D] = wi;
    q[i].e[D] = 0;
  }
  Scratch<Node<D + 1>> h(out.size());
  piece_derivatives<D + 1>(p, u, q, t, std::span(&h[0], out.size()));
  // C^(j) = (A^(j) - sum_{i=1..j} C(j,i) w^(i) C^(j-i)) / w (The NURBS Book eq. 4.8), in
  // double-double from the compensated sums.
  const auto dd_of = [&](std::size_t j, int c) { return dd::two_sum(h[j].v[c], h[j].e[c]); };
  Scratch<std::array<DoubleDouble, D>> C(out.size());
  const DoubleDouble w0 = dd_of(0, D);
  for (std::size_t j = 0; j < out.size(); ++j) {
    std::array<DoubleDouble, D> v;
    for (int c = 0; c < D; ++c) v[c] = dd_of(j, c);
    for (std::size_t i = 1; i <= j; ++i) {
      const DoubleDouble f = DoubleDouble(binomial(static_cast<int>(j), static_cast<int>(i))) * dd_of(i, D);
      for (int c = 0; c < D; ++c) v[c] -= f * C[j - i][c];
    }
    for (int c = 0; c < D; ++c) {
      C[j][c] = v[c] / w0;
      store<D>(out[j], c, scaled(C[j][c], e[c]));
    }
  }
}

}  // namespace

template <int D, class Out>
void compensated_derivatives(int p, std::span<const double> u, std::span<const Vec<D>> P,
                             std::span<const double> w, double t, std::span<Out> out) {
  piece<D, Out>(p, u, P, w, t, out);
}

template <int D, class Out>
void compensated_bezier_derivatives(std::span<const Vec<D>> P, std::span<const double> w, double t,
                                    std::span<Out> out) {
  piece<D, Out>(static_cast<int>(P.size()) - 1, {}, P, w, t, out);  // no knots: Bézier's
}

#define CASTEL_INSTANTIATE(D, Out)                                                                        \
  template void compensated_derivatives<D, Out>(int, std::span<const double>, std::span<const Vec<D>>,    \
                                                std::span<const double>, double, std::span<Out>);         \
  template void compensated_bezier_derivatives<D, Out>(std::span<const Vec<D>>, std::span<const double>, \
                                                       double, std::span<Out>);
CASTEL_INSTANTIATE(2, Vec<2>)
CASTEL_INSTANTIATE(3, Vec<3>)
CASTEL_INSTANTIATE(2, DoubleDoubleVec<2>)
CASTEL_INSTANTIATE(3, DoubleDoubleVec<3>)
#undef CASTEL_INSTANTIATE

}  // namespace castel
