#include "castel/bezier_reparametrization.hpp"

#include <algorithm>
#include <cmath>

#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

template <int D>
Bezier<D> reverse(const Bezier<D>& curve) {
  std::vector<Vec<D>> p(curve.poles().rbegin(), curve.poles().rend());
  std::vector<double> w(curve.weights().rbegin(), curve.weights().rend());
  return Bezier<D>(std::move(p), std::move(w));
}

template <int D>
Bezier<D> reparametrize(const Bezier<D>& curve, double c) {
  if (!std::isfinite(c) || !(c > 0)) throw Error("c = " + fmt_number(c) + " must be finite and > 0");
  const int n = curve.degree();
  std::vector<double> w(static_cast<std::size_t>(n) + 1);
  double ci = 1.0;
  for (int i = 0; i <= n; ++i, ci *= c) w[static_cast<std::size_t>(i)] = curve.weight(i) * ci;
  return Bezier<D>(curve.poles(), std::move(w));
}

template <int D>
Bezier<D> standard_form(const Bezier<D>& curve) {
  if (!curve.is_rational()) return curve;
  const int n = curve.degree();
  // c^n = w0 / wn makes the end weights equal; then divide by w0.
  const double c = std::pow(curve.weight(0) / curve.weight(n), 1.0 / n);
  Bezier<D> r = reparametrize(curve, c);
  std::vector<double> w = r.weights();
  const double w0 = w.front();
  for (double& v : w) v /= w0;
  w.back() = 1.0;  // exactly, whatever the rounding of the pow above
  return Bezier<D>(r.poles(), std::move(w));
}

template Bezier<2> reverse(const Bezier<2>&);
template Bezier<3> reverse(const Bezier<3>&);
template Bezier<2> reparametrize(const Bezier<2>&, double);
template Bezier<3> reparametrize(const Bezier<3>&, double);
template Bezier<2> standard_form(const Bezier<2>&);
template Bezier<3> standard_form(const Bezier<3>&);

}  // namespace castel
