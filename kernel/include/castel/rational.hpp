// Homogeneous coordinates (w P, w) of rational curves: to them and back. (The derivatives of
// a rational curve from its homogeneous ones, The NURBS Book eq. 4.8, are taken in
// compensated_de_boor.cpp.)
#pragma once

#include "castel/vec.hpp"

namespace castel {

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
