// OCCT's own evaluation of castel curves: the peer that castel verify and the benchmarks
// measure the kernel against. The curve goes to OCCT exactly (to_occt); B-splines evaluate
// with Geom(2d)_BSplineCurve::LocalD3 on the span castel's Side picks at a knot (D0..D3 would
// give the right-hand limit there, occt-cgal.md §1.1), Béziers with Geom(2d)_BezierCurve::D3.
// No OCCT header here: the command line includes it.
#pragma once

#include <memory>
#include <vector>

#include "castel/bezier.hpp"
#include "castel/bspline.hpp"

namespace castel::occt {

template <int D>
class OcctEvaluator {
 public:
  /// Throws castel::Error for what to_occt refuses (degree above 25, an interior break).
  explicit OcctEvaluator(const BSpline<D>& curve);
  explicit OcctEvaluator(const Bezier<D>& curve);
  ~OcctEvaluator();
  OcctEvaluator(OcctEvaluator&&) noexcept;
  OcctEvaluator& operator=(OcctEvaluator&&) noexcept;

  /// d[0..k] at t (0 <= k <= 3), as OCCT computes them; OCCT exceptions become castel::Error.
  std::vector<Vec<D>> derivatives(double t, int k, Side side = Side::right) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace castel::occt
