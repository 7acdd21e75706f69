// From the derivatives of a curve in homogeneous coordinates (w C, w) to those of C.
#pragma once

#include <vector>

#include "castel/vec.hpp"

namespace castel {

/// Given h[j] = (A^(j), w^(j)) for j = 0..k, where A = w C, returns C^(j) for j = 0..k:
/// C^(k) = (A^(k) - sum_{i=1..k} C(k,i) w^(i) C^(k-i)) / w (The NURBS Book eq. 4.8, A4.2).
template <int D>
std::vector<Vec<D>> rational_derivatives(const std::vector<Vec<D + 1>>& h);

/// The Euclidean point of a homogeneous one.
template <int D>
Vec<D> project(const Vec<D + 1>& h) {
  Vec<D> p;
  for (int i = 0; i < D; ++i) p[i] = h[i] / h[D];
  return p;
}

/// (w P, w).
template <int D>
Vec<D + 1> lift(const Vec<D>& p, double w) {
  Vec<D + 1> h;
  for (int i = 0; i < D; ++i) h[i] = w * p[i];
  h[D] = w;
  return h;
}

}  // namespace castel
