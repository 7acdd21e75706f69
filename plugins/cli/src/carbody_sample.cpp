#include "carbody_sample.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "castel/error.hpp"
#include "castel/function_approximation.hpp"
#include "castel/joint_continuity.hpp"

namespace castel::cli {

namespace {

using V = Vec<3>;

V xz(double x, double z) { return {{x, 0.0, z}}; }  // the side view: the plane y = 0
V xyz(double x, double y, double z) { return {{x, y, z}}; }

/// A clamped piece on [0, 1]: a Bézier curve when it has no interior knot.
struct Piece {
  std::string name;
  int degree = 0;
  std::vector<double> knots;
  std::vector<V> poles;
};

Piece bezier(std::string name, std::vector<V> poles) {
  const std::size_t n = poles.size();
  std::vector<double> knots(n, 0.0);
  knots.insert(knots.end(), n, 1.0);
  return {std::move(name), static_cast<int>(n) - 1, std::move(knots), std::move(poles)};
}

Piece bspline(std::string name, int degree, const std::vector<std::pair<double, int>>& interior,
              std::vector<V> poles) {
  const auto ends = static_cast<std::size_t>(degree + 1);
  std::vector<double> knots(ends, 0.0);
  for (const auto& [u, multiplicity] : interior) knots.insert(knots.end(), static_cast<std::size_t>(multiplicity), u);
  knots.insert(knots.end(), ends, 1.0);
  if (poles.size() + ends != knots.size())
    throw Error("carbody sample: " + name + " has " + std::to_string(poles.size()) + " poles, its knots need " +
                std::to_string(knots.size() - ends));
  return {std::move(name), degree, std::move(knots), std::move(poles)};
}

/// d[0..3] at the piece's start, or at its end (from the left).
std::vector<V> derivatives_at(const Piece& p, bool at_end) {
  const BSpline<3> c(p.degree, p.knots, p.poles);
  return c.derivatives(at_end ? 1.0 : 0.0, 3, Extrapolation::error, at_end ? Side::left : Side::right);
}

/// Moves the order + 1 poles nearest the start (or end) so that d[0..order] are the
/// derivatives there: at a clamped end the j-th derivative is a combination of the j + 1
/// nearest poles, the farthest of them with a non-zero coefficient (The NURBS Book eq. 3.9),
/// so the poles follow one by one.
void impose(Piece& p, const std::vector<V>& d, int order, bool at_end) {
  const int n = static_cast<int>(p.poles.size());
  const int span = at_end ? n - 1 : p.degree;
  const auto basis = basis_function_derivatives(span, at_end ? 1.0 : 0.0, p.degree, order, p.knots);
  const auto pole = [&](int r) -> V& { return p.poles[static_cast<std::size_t>(span - p.degree + r)]; };
  for (int j = 0; j <= order; ++j) {
    const auto& N = basis[static_cast<std::size_t>(j)];
    const int moved = at_end ? p.degree - j : j;
    V rest = d[static_cast<std::size_t>(j)];
    for (int k = 1; k <= j; ++k) {  // the nearer poles, already placed
      const int r = at_end ? moved + k : moved - k;
      rest -= N[static_cast<std::size_t>(r)] * pole(r);
    }
    pole(moved) = rest / N[static_cast<std::size_t>(moved)];
  }
}

/// Barsky and DeRose 1989's Beta-constraints: the derivatives of the same curve after a
/// reparametrisation with du/dt = beta1 > 0, d2u/dt2 = beta2, d3u/dt3 = beta3 (the chain
/// rule). A piece starting with them continues d with G3: its unit tangent, curvature vector
/// and dK/ds are d's; its parametric order is C0 unless beta1 = 1, C1 unless beta2 = 0 too.
std::vector<V> beta_constraint(const std::vector<V>& d, double beta1, double beta2, double beta3) {
  return {d[0], beta1 * d[1], beta1 * beta1 * d[2] + beta2 * d[1],
          beta1 * beta1 * beta1 * d[3] + 3 * beta1 * beta2 * d[2] + beta3 * d[1]};
}

V unit_tangent(const std::vector<V>& d) { return d[1] / norm(d[1]); }

/// D2's part across the tangent: |D1|^2 times the curvature vector.
V across_tangent(const std::vector<V>& d) {
  const V t = unit_tangent(d);
  return d[2] - dot(d[2], t) * t;
}

/// The beta2 that leaves the outgoing D2 across the tangent (no acceleration along it), so
/// that the poles next to the joint stay evenly spaced: beta1^2 D2.T + beta2 |D1| = 0.
double even_beta2(const std::vector<V>& d, double beta1) {
  return -beta1 * beta1 * dot(d[2], unit_tangent(d)) / norm(d[1]);
}

/// After beta_constraint(d, beta1, ...): the curvature vector scaled by `scale` and turned
/// about the tangent by `turn_deg` (G1, not G2). D2 across the tangent is beta1^2 |D1|^2 K,
/// so K becomes exactly scale R K.
void bend_curvature(std::vector<V>& out, const std::vector<V>& in, double beta1, double scale, double turn_deg) {
  const V n = across_tangent(in);
  const double a = turn_deg * std::numbers::pi / 180;
  const V turned = std::cos(a) * n + std::sin(a) * cross(unit_tangent(in), n);
  out[2] += beta1 * beta1 * (scale * turned - n);
}

/// After beta_constraint: dK/ds changed by `fraction` of max(|dK/ds|, |K|^2), along the
/// principal normal (G2, not G3). A change E of D3 across the tangent changes dK/ds by
/// E / |D1|^3 (D3 enters dK/ds only through D3 - (D3.T) T, over |D1|^3).
void bend_curvature_rate(std::vector<V>& out, const std::vector<V>& in, double fraction) {
  const JointContinuity m = analyse_joint<3>(in, in);  // its curvature and dK/ds, as castel measures them
  const V n = across_tangent(in);
  const double scale = fraction * std::max(m.curvature_rate_in, m.curvature_in * m.curvature_in);
  const double speed = norm(out[1]);
  out[3] += (scale * speed * speed * speed / norm(n)) * n;
}

/// The next piece's first order + 1 poles from the previous piece's end through `joint`.
void continue_from(Piece& next, const Piece& previous, int order,
                   const std::function<std::vector<V>(const std::vector<V>&)>& joint) {
  impose(next, joint(derivatives_at(previous, true)), order, false);
}

std::vector<Piece> side_silhouette() {
  // Clockwise in the side view, from the top of the nose: each piece's free poles are its
  // design, the poles next to a joint come from the joint's construction.
  Piece bonnet = bezier("bonnet", {xz(60, 760), xz(100, 785), xz(170, 815), xz(290, 855), xz(520, 915),
                                   xz(850, 965), xz(1200, 992), xz(1520, 1000)});
  // G0: the cowl, a corner (P1 free).
  Piece windscreen = bezier("windscreen", {xz(1520, 1000), xz(1600, 1050), xz(1700, 1120), xz(1830, 1215),
                                           xz(1980, 1310), xz(2120, 1380), xz(2260, 1440)});
  // G2, not G3; C0 by speed (beta1 = 1.5); simple knots of a quintic: C4.
  Piece roof = bspline("roof", 5, {{0.3, 1}, {0.65, 1}},
                       {{}, {}, {}, {}, xz(2950, 1610), xz(3200, 1590), xz(3400, 1530), xz(3500, 1490)});
  continue_from(roof, windscreen, 3, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 1.25, even_beta2(d, 1.25), 0.0);
    bend_curvature_rate(out, d, 0.5);
    return out;
  });
  // G3, C0 by speed (beta1 = 0.5).
  Piece rear_window = bezier("rear_window", {{}, {}, {}, {}, xz(3990, 1230), xz(4050, 1170), xz(4100, 1122),
                                             xz(4140, 1082), xz(4175, 1052)});
  continue_from(rear_window, roof, 3, [](const std::vector<V>& d) { return beta_constraint(d, 0.8, even_beta2(d, 0.8), 0.0); });
  // G1, not G2 (curvature 1.25 times); C1 (beta1 = 1).
  Piece boot_lid = bezier("boot_lid", {{}, {}, {}, xz(4260, 970), xz(4310, 955), xz(4360, 948), xz(4410, 946),
                                       xz(4460, 945)});
  continue_from(boot_lid, rear_window, 2, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 1.0, 0.0, 0.0);
    bend_curvature(out, d, 1.0, 1.25, 0.0);
    return out;
  });
  // G0: the boot lid's trailing edge, a corner. The quintic's knot of multiplicity 5 (C0)
  // has its junction pole on the segment of its neighbours, at 0.4: G1, speed ratio 1.5.
  Piece tail = bspline("tail", 5, {{0.5, 5}},
                       {xz(4460, 945), xz(4480, 890), xz(4485, 820), xz(4495, 740), xz(4500, 660), {},
                        xz(4495, 480), xz(4485, 420), xz(4460, 370), xz(4420, 335), xz(4360, 315)});
  tail.poles[5] = lerp(tail.poles[4], tail.poles[6], 0.4);
  // G2, not G3; C2 (beta1 = 1, beta2 = 0). Knots: multiplicity 3 (C2), 4 (C1).
  Piece sill = bspline("sill", 5, {{0.3, 3}, {0.65, 4}},
                       {{}, {}, {}, {}, xz(4100, 292), xz(3700, 296), xz(3200, 300), xz(2600, 330),
                        xz(2000, 302), xz(1400, 300), xz(800, 296), xz(330, 315), xz(250, 330)});
  continue_from(sill, tail, 3, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 1.0, 0.0, 0.0);
    bend_curvature_rate(out, d, 0.5);
    return out;
  });
  // G1, not G2 (curvature 0.8 times); C0 by speed (beta1 = 0.7). The end: G3 and C3 into
  // the bonnet (the same derivatives), closing the wire.
  Piece nose = bezier("nose", {{}, {}, {}, xz(5, 590), {}, {}, {}, {}});
  continue_from(nose, sill, 2, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 0.7, even_beta2(d, 0.7), 0.0);
    bend_curvature(out, d, 0.7, 0.8, 0.0);
    return out;
  });
  impose(nose, derivatives_at(bonnet, false), 3, true);
  return {bonnet, windscreen, roof, rear_window, boot_lid, tail, sill, nose};
}

std::vector<Piece> front_wheel_arch() {
  // From the front, over the wheel (centre x = 800, z = 330), the lip flaring out in y.
  Piece front = bezier("arch_front", {xyz(420, 880, 300), xyz(430, 882, 380), xyz(455, 886, 460),
                                      xyz(495, 891, 535), xyz(550, 896, 600), xyz(615, 900, 650),
                                      xyz(690, 903, 690)});
  // G3, C1 (beta1 = 1, beta2 = 0.3); a simple knot of a degree-7 curve: C6.
  Piece crown = bspline("arch_crown", 7, {{0.5, 1}},
                        {{}, {}, {}, {}, xyz(930, 908, 770), xyz(1010, 905, 745), xyz(1075, 900, 705),
                         xyz(1120, 896, 665), xyz(1150, 893, 620)});
  continue_from(crown, front, 3, [](const std::vector<V>& d) { return beta_constraint(d, 1.0, 0.3, 0.0); });
  // G2, not G3; C1 (beta1 = 1, beta2 = -0.25).
  Piece rear = bezier("arch_rear", {{}, {}, {}, {}, xyz(1215, 883, 390), xyz(1215, 881, 340), xyz(1212, 880, 300)});
  continue_from(rear, crown, 3, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 0.5, even_beta2(d, 0.5), 0.0);
    bend_curvature_rate(out, d, 0.5);
    return out;
  });
  return {front, crown, rear};
}

std::vector<Piece> shoulder_line() {
  // From the headlamp to the tail lamp, bulging out in y and rising in z.
  Piece front = bezier("shoulder_front", {xyz(350, 760, 900), xyz(550, 790, 915), xyz(750, 815, 928),
                                          xyz(950, 835, 938), xyz(1150, 850, 946), xyz(1350, 862, 952),
                                          xyz(1550, 871, 957), xyz(1750, 878, 961), xyz(1950, 883, 965),
                                          xyz(2150, 887, 968)});
  // G3 in 3D (torsion too), C0 by speed (beta1 = 0.8). Knots of the sextic: multiplicity 3
  // (C3), multiplicity 4 (C2).
  Piece mid = bspline("shoulder_mid", 6, {{0.3, 3}, {0.55, 4}},
                      {{}, {}, {}, {}, xyz(2460, 891, 971), xyz(2580, 892, 972), xyz(2700, 892, 974),
                       xyz(2820, 891, 976), xyz(2940, 889, 978), xyz(3060, 886, 980), xyz(3180, 882, 982),
                       xyz(3300, 877, 985), xyz(3420, 871, 988), xyz(3540, 864, 991)});
  continue_from(mid, front, 3, [](const std::vector<V>& d) { return beta_constraint(d, 0.8, -0.1, 0.05); });
  // G1, not G2: the curvature vector turned 25 degrees about the tangent, its length kept;
  // C0 by speed (beta1 = 0.5).
  Piece rear = bezier("shoulder_rear", {{}, {}, {}, xyz(3850, 845, 998), xyz(3950, 838, 1000), xyz(4050, 830, 1003),
                                        xyz(4150, 820, 1006), xyz(4230, 810, 1008), xyz(4300, 800, 1010)});
  continue_from(rear, mid, 2, [](const std::vector<V>& d) {
    auto out = beta_constraint(d, 0.5, 0.0, 0.0);
    bend_curvature(out, d, 0.5, 1.0, 25.0);
    return out;
  });
  return {front, mid, rear};
}

// The lecture's helix, r = 10, b = 2, t in [0, 4 pi] (lecture 14).
V helix(double t) { return {{10 * std::cos(t), 10 * std::sin(t), 2 * t}}; }

// The lecture's tennis-ball seam, a = 1, b = 1/3, c = 2/sqrt(3), d = 0: on the ball of radius
// 4/3 (mathcurve.com, "Seam line of a tennis ball"; tests/test_fitting.cpp on the sign of y).
V tennis_ball_seam(double t) {
  const double a = 1, b = 1.0 / 3, c = 2 / std::sqrt(3.0);
  const double s = t + std::numbers::pi / 4;
  return {{a * std::cos(s) - b * std::cos(3 * s), a * std::sin(s) + b * std::sin(3 * s), c * std::sin(2 * t)}};
}

void add_wire(DocumentOf<3>& doc, const std::string& name, const std::vector<Piece>& pieces, bool closed) {
  Wire wire{name, {}, {}, closed};
  for (const Piece& p : pieces) {
    wire.curves.emplace_back(p.name);
    if (p.knots.size() == 2 * p.poles.size())
      doc.curves.emplace_back(p.name, BezierSource<3>{p.poles, {}});
    else
      doc.curves.emplace_back(p.name, BSplineSource<3>{p.degree, p.knots, p.poles, {}, false});
  }
  doc.wires.push_back(std::move(wire));
}

void add_fit(DocumentOf<3>& doc, const std::string& name, const std::function<V(double)>& f, double last) {
  const FunctionFit<3> fit = approximate_function<3>(f, 0.0, last, 1e-3);
  const BSpline<3>& c = fit.curve;
  doc.curves.emplace_back(name, BSplineSource<3>{c.degree(), c.knots(), c.poles(), c.weights(), false});
}

}  // namespace

DocumentOf<3> carbody_sample() {
  DocumentOf<3> doc;
  doc.units = "mm";
  add_wire(doc, "side_silhouette", side_silhouette(), true);
  add_wire(doc, "front_wheel_arch", front_wheel_arch(), false);
  add_wire(doc, "shoulder_line", shoulder_line(), false);
  add_fit(doc, "helix", helix, 4 * std::numbers::pi);
  add_fit(doc, "tennis_ball_seam", tennis_ball_seam, 2 * std::numbers::pi);
  return doc;
}

}  // namespace castel::cli
