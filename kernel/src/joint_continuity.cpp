#include "castel/joint_continuity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "castel/differential_geometry.hpp"
#include "castel/error.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

// A computed quantity is 0 when it is below this fraction of the magnitudes of the terms it
// was computed from: rounding, not geometry.
constexpr double noise = 1e-12;

// The angle between two vectors in degrees, 0 to 180 (atan2 of |a x b| and a . b: accurate
// near 0 and 180 as acos is not).
template <int D>
double angle_deg(const Vec<D>& a, const Vec<D>& b) {
  return std::atan2(cross_norm(a, b), dot(a, b)) * 180.0 / std::numbers::pi;
}

// The curvature vector K and its arc-length derivative at a regular point (v = C' != 0):
// with N = a |v|^2 - (a . v) v, K = N / |v|^4 and
// dK/ds = (N' |v|^2 - 4 (v . a) N) / |v|^7, N' = j |v|^2 + (v . a) a - (j . v + |a|^2) v.
// Each is set to 0 where it is below `noise` of its terms' magnitude.
template <int D>
struct CurvatureVector {
  Vec<D> K, rate;
};

template <int D>
CurvatureVector<D> curvature_vector(const std::vector<Vec<D>>& d) {
  const Vec<D>&v = d[1], &a = d[2], &j = d[3];
  const double v2 = dot(v, v), sv = std::sqrt(v2), av = dot(a, v), na = norm(a), nj = norm(j);
  const Vec<D> N = a * v2 - av * v;
  const Vec<D> N1 = j * v2 + av * a - (dot(j, v) + na * na) * v;
  CurvatureVector<D> c;
  if (norm(N) > noise * 2 * na * v2) c.K = N / (v2 * v2);
  const Vec<D> rate = (N1 * v2 - 4 * av * N) / (v2 * v2 * v2 * sv);
  // |N'| |v|^2 <= (2 |j| |v|^2 + 2 |a|^2 |v|) |v|^2 and |4 (v . a) N| <= 8 |a|^2 |v|^3.
  const double rate_terms = (2 * nj * v2 + 10 * na * na * sv) * v2 / (v2 * v2 * v2 * sv);
  if (norm(rate) > noise * rate_terms) c.rate = rate;
  return c;
}

// |a - b| / max(|a|, |b|, floor): 0 when both are 0.
template <int D>
double relative_difference(const Vec<D>& a, const Vec<D>& b, double floor = 0) {
  const double m = std::max({norm(a), norm(b), floor});
  return m > 0 ? norm(a - b) / m : 0.0;
}

template <int D>
void check_side(const std::vector<Vec<D>>& d, const char* name) {
  if (d.size() != 4)
    throw Error(std::string(name) + ": 4 vectors are needed (the point and 3 derivatives), got " +
                std::to_string(d.size()));
  for (std::size_t k = 0; k < 4; ++k)
    if (!is_finite(d[k])) throw Error(std::string(name) + "[" + std::to_string(k) + "] is not finite");
}

}  // namespace

template <int D>
std::vector<Vec<D>> reversed_derivatives(std::vector<Vec<D>> d) {
  for (std::size_t k = 1; k < d.size(); k += 2) d[k] = -d[k];
  return d;
}

template <int D>
JointContinuity analyse_joint(const std::vector<Vec<D>>& in, const std::vector<Vec<D>>& out,
                              const ContinuityTolerances& tol, double in_scale, double out_scale) {
  check_side(in, "in");
  check_side(out, "out");
  JointContinuity r;
  r.gap = distance(in[0], out[0]);
  if (!(r.gap <= tol.position)) {
    r.reason = "gap above the position tolerance";
    return r;  // C = G = -1
  }
  r.C = r.G = 0;
  // Parametric: C_k while every D_j, j <= k, agrees.
  for (int j = 1; j <= 3; ++j) {
    const auto J = static_cast<std::size_t>(j);
    r.derivative_rel[j] = relative_difference(in[J], out[J]);
    if (r.C == j - 1 && r.derivative_rel[j] <= tol.derivative) r.C = j;
  }
  const double s_in = norm(in[1]), s_out = norm(out[1]);
  if (s_in > 0 && s_out > 0) r.speed_ratio = s_out / s_in;
  const FrenetFrame<D> f_in = frenet_frame(in, in_scale), f_out = frenet_frame(out, out_scale);
  const bool point_in = f_in.tangent_order == 0, point_out = f_out.tangent_order == 0;
  if (point_in || point_out) {
    r.reason = point_in ? "zero-length curve coming in" : "zero-length curve going out";
    return r;
  }
  // At regular ends C_k implies G_k: where the relative derivative test says more, the
  // geometry's order caps it.
  const bool regular = f_in.regular && f_out.regular;
  const auto capped = [&] {
    if (regular) r.C = std::min(r.C, r.G);
    return r;
  };
  const Vec<D> tangent_in = f_in.tangent_order % 2 == 0 ? -f_in.tangent : f_in.tangent;
  r.angle_deg = angle_deg(tangent_in, f_out.tangent);
  if (!(r.angle_deg <= tol.angle_deg)) {
    r.reason = r.angle_deg >= 180 - tol.angle_deg ? "cusp: the tangent reverses"
               : r.angle_deg > 179                ? "near-cusp: the tangent almost reverses"
                                                  : "corner: tangents differ";
    return capped();
  }
  r.G = 1;
  r.curvature_measured = true;
  if (!f_in.regular || !f_out.regular) {
    r.curvature_in = f_in.curvature;
    r.curvature_out = f_out.curvature;
    r.reason = "first derivative vanishes: the tangent is the first non-zero derivative's; G2 and above not measured";
    return capped();
  }
  CurvatureVector<D> k_in = curvature_vector(in), k_out = curvature_vector(out);
  const double straight = tol.straight_curvature.value_or(0.0);
  for (CurvatureVector<D>* k : {&k_in, &k_out})
    if (norm(k->K) <= straight) k->K = Vec<D>{};
  r.curvature_in = norm(k_in.K);
  r.curvature_out = norm(k_out.K);
  const double kmax = std::max(r.curvature_in, r.curvature_out);
  r.curvature_rel = kmax > 0 ? std::fabs(r.curvature_out - r.curvature_in) / kmax : 0.0;
  r.curvature_angle_deg = r.curvature_in > 0 && r.curvature_out > 0 ? angle_deg(k_in.K, k_out.K) : 0.0;
  r.curvature_vector_rel = relative_difference(k_in.K, k_out.K);
  r.curvature_rate_in = norm(k_in.rate);
  r.curvature_rate_out = norm(k_out.rate);
  r.curvature_rate_rel = relative_difference(k_in.rate, k_out.rate, kmax * kmax);
  if (!(r.curvature_vector_rel <= tol.curvature) || !(r.curvature_angle_deg <= tol.angle_deg)) {
    r.reason = (r.curvature_in == 0) != (r.curvature_out == 0) ? "straight on one side, curved on the other"
               : r.curvature_angle_deg > tol.angle_deg    ? "curvature vectors point different ways"
                                                          : "curvature differs";
    return capped();
  }
  r.G = 2;
  if (!(r.curvature_rate_rel <= tol.curvature)) {
    r.reason = "curvature's rate of change differs";
    return capped();
  }
  r.G = 3;
  return capped();
}

template std::vector<Vec<2>> reversed_derivatives<2>(std::vector<Vec<2>>);
template std::vector<Vec<3>> reversed_derivatives<3>(std::vector<Vec<3>>);
template JointContinuity analyse_joint<2>(const std::vector<Vec<2>>&, const std::vector<Vec<2>>&,
                                          const ContinuityTolerances&, double, double);
template JointContinuity analyse_joint<3>(const std::vector<Vec<3>>&, const std::vector<Vec<3>>&,
                                          const ContinuityTolerances&, double, double);

}  // namespace castel
