#include "castel/tessellation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <span>
#include <string>
#include <utility>

#include "castel/bounding_box.hpp"
#include "castel/bezier_subdivision.hpp"
#include "castel/bspline_decomposition.hpp"
#include "castel/chord_deviation.hpp"
#include "castel/error.hpp"
#include "castel/format.hpp"

namespace castel {

namespace {

// 5-point Gauss–Legendre on [-1, 1] (Abramowitz and Stegun, Table 25.4).
constexpr std::array<double, 3> gl5_x = {0.0, 0.5384693101056830910363144, 0.9061798459386639927976269};
constexpr std::array<double, 3> gl5_w = {0.5688888888888888888888889, 0.4786286704993664680412915,
                                         0.2369268850561890875142640};

template <int D>
struct Piece {
  std::span<const Vec<D + 1>> h;  // homogeneous control points (in a BezierPieces' storage)
  double first, last;             // the B-spline's parameters it covers
  double local(double t) const { return std::clamp((t - first) / (last - first), 0.0, 1.0); }
};

template <int D>
Vec<D> project(const Vec<D + 1>& h) {
  Vec<D> p;
  const double w = h[static_cast<std::size_t>(D)];
  for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) p[k] = w == 1 ? h[k] : h[k] / w;  // x / 1 is x
  return p;
}

// C, C' and C'' with respect to the piece's own u, in plain double (for N*; the certificate
// and the vertices do not use these): de Casteljau down to three homogeneous points, their
// quadratic's derivatives, and the quotient rule.
// C, C' and C'' from the homogeneous A = (w C, w) and its derivatives A', A'' (the
// quotient rule, The NURBS Book eq. 4.8): C' = (A' - w' C) / w, C'' = (A'' - 2 w' C' - w'' C) / w.
template <int D>
std::array<Vec<D>, 3> quotient_rule(const Vec<D + 1>& a, const Vec<D + 1>& a1, const Vec<D + 1>& a2) {
  const std::size_t w = static_cast<std::size_t>(D);
  const Vec<D> c = project<D>(a);
  Vec<D> d1, d2;
  if (a[w] == 1 && a1[w] == 0 && a2[w] == 0) {  // a polynomial's: the same values, no division
    for (std::size_t k = 0; k < w; ++k) d1[k] = a1[k], d2[k] = a2[k];
    return {c, d1, d2};
  }
  for (std::size_t k = 0; k < w; ++k) d1[k] = (a1[k] - a1[w] * c[k]) / a[w];
  for (std::size_t k = 0; k < w; ++k) d2[k] = (a2[k] - 2 * a1[w] * d1[k] - a2[w] * c[k]) / a[w];
  return {c, d1, d2};
}

template <int D>
std::array<Vec<D>, 3> piece_derivatives(std::span<const Vec<D + 1>> h, double u) {
  const std::size_t n = h.size() - 1;
  Vec<D + 1> a, a1, a2;
  if (n == 1) {
    a = (1 - u) * h[0] + u * h[1];
    a1 = h[1] - h[0];
  } else {
    std::vector<Vec<D + 1>> q(h.begin(), h.end());
    for (std::size_t r = 1; r + 2 <= n; ++r)
      for (std::size_t i = 0; i + r <= n; ++i) q[i] = (1 - u) * q[i] + u * q[i + 1];
    const Vec<D + 1> l = (1 - u) * q[0] + u * q[1], r = (1 - u) * q[1] + u * q[2];
    const double dn = static_cast<double>(n);
    a = (1 - u) * l + u * r;
    a1 = dn * (r - l);
    a2 = dn * (dn - 1) * (q[2] - 2.0 * q[1] + q[0]);
  }
  return quotient_rule<D>(a, a1, a2);
}

// sqrt(curvature) |C'|: the density of N* (sqrt(k) ds) per unit of u.
template <int D>
double sqrt_curvature_density(std::span<const Vec<D + 1>> h, double u) {
  const auto d = piece_derivatives<D>(h, u);
  const double speed = norm(d[1]);
  if (!(speed > 0)) return 0;
  return std::sqrt(cross_norm(d[1], d[2]) / speed);
}

template <int D>
double gauss5(std::span<const Vec<D + 1>> h, double a, double b) {
  const double m = 0.5 * (a + b), r = 0.5 * (b - a);
  double s = gl5_w[0] * sqrt_curvature_density<D>(h, m);
  for (std::size_t i = 1; i < 3; ++i)
    s += gl5_w[i] * (sqrt_curvature_density<D>(h, m - r * gl5_x[i]) + sqrt_curvature_density<D>(h, m + r * gl5_x[i]));
  return s * r;
}

// The integral of sqrt(k) ds over [a, b] of the piece, adaptively to `tol` (absolute):
// 5-point Gauss–Legendre on halves until the halves agree with the whole.
template <int D>
double integrate(std::span<const Vec<D + 1>> h, double a, double b, double whole, double tol, int depth) {
  const double m = 0.5 * (a + b);
  const double left = gauss5<D>(h, a, m), right = gauss5<D>(h, m, b);
  if (std::abs(left + right - whole) <= tol || depth >= 12) return left + right;
  return integrate<D>(h, a, m, left, 0.5 * tol, depth + 1) + integrate<D>(h, m, b, right, 0.5 * tol, depth + 1);
}

// The integral of sqrt(k) ds over all the pieces, each to `relative` of its own, with an
// absolute floor: a straight piece's integrand is rounding noise, which no subdivision would
// settle (1e-7 sqrt(size) is below 1e-3 of a segment at any tolerance the rounding floor
// allows).
template <int D>
double sqrt_curvature_integral(const std::vector<Piece<D>>& pieces, double relative) {
  double total = 0;
  for (const auto& p : pieces) {
    std::vector<Vec<D>> poles;
    for (const auto& h : p.h) poles.push_back(project<D>(h));
    const double whole = gauss5<D>(p.h, 0, 1), floor = 1e-7 * std::sqrt(bounding_box(poles).diagonal());
    total += integrate<D>(p.h, 0, 1, whole, std::max({relative * whole, floor, 1e-300}), 0);
  }
  return total;
}

// The curve's Bézier pieces, their poles in one array (bezier_homogeneous).
template <int D>
struct BezierPieces {
  detail::HomogeneousBSpline<D> storage;
  std::vector<Piece<D>> list;

  explicit BezierPieces(const BSpline<D>& curve) : storage(detail::bezier_homogeneous(curve)) {
    const auto p = static_cast<std::size_t>(storage.degree);
    const std::span<const Vec<D + 1>> poles(storage.poles);
    for (std::size_t i = p; i < poles.size(); ++i)
      if (storage.knots[i] < storage.knots[i + 1])
        list.push_back({poles.subspan(i - p, p + 1), storage.knots[i], storage.knots[i + 1]});
  }
  BezierPieces(const BezierPieces&) = delete;  // list points into storage
};

// Cusps: zeros of C' inside the pieces, where the hodograph's numerator w A' - w' A (a
// Bernstein polynomial of degree 2n - 1, the product rule on Bernstein forms; for a
// polynomial piece simply n (P_{i+1} - P_i)) reaches the origin. The control points' box
// excludes the origin almost everywhere; where it does not, de Casteljau halves it, down to a
// box below 1e-10 of the hodograph's size, which is taken as a zero.
template <int D>
std::vector<Vec<D>> hodograph_numerator(std::span<const Vec<D + 1>> h) {
  const std::size_t n = h.size() - 1, w = static_cast<std::size_t>(D);
  std::vector<Vec<D + 1>> d(n);  // A' and w' in degree n - 1 (without the factor n)
  for (std::size_t i = 0; i < n; ++i) d[i] = h[i + 1] - h[i];
  bool rational = false;
  for (const auto& p : h) rational = rational || p[w] != h[0][w];
  if (!rational) {
    std::vector<Vec<D>> out(n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < w; ++k) out[i][k] = d[i][k] / h[0][w];
    return out;
  }
  // (w A' - w' A) in degree 2n - 1: sum over i + j = k of C(n, i) C(n-1, j) / C(2n-1, k)
  // (w_i d_j - dw_j A_i).
  const std::size_t m = 2 * n - 1;
  std::vector<Vec<D>> out(m + 1);
  const auto c = [](std::size_t a, std::size_t b) { return binomial(static_cast<int>(a), static_cast<int>(b)); };
  for (std::size_t i = 0; i <= n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      const double f = c(n, i) * c(n - 1, j) / c(m, i + j);
      for (std::size_t k = 0; k < w; ++k) out[i + j][k] += f * (h[i][w] * d[j][k] - d[j][w] * h[i][k]);
    }
  return out;
}

template <int D>
void find_zeros(std::vector<Vec<D>> q, double a, double b, double size, int depth, std::vector<double>& zeros) {
  for (std::size_t k = 0; k < static_cast<std::size_t>(D); ++k) {
    double lo = q[0][k], hi = q[0][k];
    for (const auto& p : q) lo = std::min(lo, p[k]), hi = std::max(hi, p[k]);
    if (lo > 0 || hi < 0) return;  // the box misses the origin
  }
  double extent = 0;
  for (const auto& p : q) extent = std::max(extent, distance(p, q[0]));
  if (extent <= 1e-10 * size || depth >= 60) {
    zeros.push_back(0.5 * (a + b));
    return;
  }
  auto [left, right] = detail::de_casteljau_split(std::move(q), 0.5);
  const double m = 0.5 * (a + b);
  find_zeros<D>(std::move(left), a, m, size, depth + 1, zeros);
  find_zeros<D>(std::move(right), m, b, size, depth + 1, zeros);
}

// A polynomial piece whose hodograph's control points P_{i+1} - P_i have a box that misses
// the origin has no cusp (find_zeros' first test, before any allocation).
template <int D>
bool polynomial_hodograph_misses_origin(std::span<const Vec<D + 1>> h) {
  const auto w = static_cast<std::size_t>(D);
  for (const auto& q : h)
    if (q[w] != h[0][w]) return false;
  for (std::size_t k = 0; k < w; ++k) {
    double lo = h[1][k] - h[0][k], hi = lo;
    for (std::size_t i = 1; i + 1 < h.size(); ++i) {
      const double d = h[i + 1][k] - h[i][k];
      lo = std::min(lo, d), hi = std::max(hi, d);
    }
    if (lo > 0 || hi < 0) return true;
  }
  return false;
}

template <int D>
std::vector<double> cusps(const std::vector<Piece<D>>& pieces) {
  std::vector<double> out;
  for (const auto& p : pieces) {
    if (polynomial_hodograph_misses_origin<D>(p.h)) continue;  // most pieces, without allocating
    auto q = hodograph_numerator<D>(p.h);
    double size = 0;
    for (const auto& v : q) size = std::max(size, norm(v));
    if (!(size > 0)) continue;  // a point: no direction at all
    std::vector<double> zeros;
    find_zeros<D>(std::move(q), 0.0, 1.0, size, 0, zeros);
    for (double u : zeros) {
      const double t = u < 1e-9 ? p.first : u > 1 - 1e-9 ? p.last : p.first + u * (p.last - p.first);
      if (out.empty() || t - out.back() > 1e-9 * (p.last - p.first)) out.push_back(t);
    }
  }
  return out;
}

template <int D>
struct Tessellator {
  const BSpline<D>& curve;
  const TessellationOptions& options;
  const BezierPieces<D> bezier;
  const std::vector<Piece<D>>& pieces = bezier.list;

  // The rounding of one more de Casteljau split of a piece (n levels of convex combinations,
  // each within 2.5 eps of the largest coordinate), taken as half the bound's own allowance
  // (chord_deviation.hpp: 8 (n + 2) eps, which covers the piece's restriction and the trial's).
  const double split_rounding;

  Tessellator(const BSpline<D>& c, const TessellationOptions& o)
      : curve(c), options(o), bezier(c), split_rounding(split_rounding_of(c)) {}

  static double split_rounding_of(const BSpline<D>& c) {
    double coordinate = 0;
    for (const auto& p : c.poles()) coordinate = std::max(coordinate, max_abs(p));
    return 4.0 * (c.degree() + 2) * std::numeric_limits<double>::epsilon() * coordinate;
  }

  std::size_t piece_index(double t) const {
    const auto it = std::upper_bound(pieces.begin(), pieces.end(), t,
                                     [](double x, const Piece<D>& p) { return x < p.last; });
    return std::min(static_cast<std::size_t>(it - pieces.begin()), pieces.size() - 1);
  }

  // The kernel's point at t (compensated de Boor; one-sided from the left at the domain's end).
  Vec<D> point(double t) const {
    return curve.evaluate(t, Extrapolation::error, t >= curve.domain().last ? Side::left : Side::right);
  }

  // The curve at t by de Casteljau on its piece (as accurate as the pieces, a fraction of the
  // kernel's compensated evaluation): the vertices that no trial ended at.
  Vec<D> vertex(double t) const {
    const Piece<D>& p = pieces[piece_index(t)];
    thread_local std::vector<Vec<D + 1>> q;
    q.assign(p.h.begin(), p.h.end());
    const double u = p.local(t), s = 1 - u;
    for (std::size_t r = q.size() - 1; r > 0; --r)
      for (std::size_t i = 0; i < r; ++i) q[i] = s * q[i] + u * q[i + 1];
    return project<D>(q[0]);
  }

  // A chord's start: its parameter, its point, and its piece from there to the piece's end
  // (restricted once, reused by every trial end).
  struct From {
    double a;
    Vec<D> A;
    std::size_t k;
    std::vector<Vec<D + 1>> right;
    int chained = 0;  // the de Casteljau splits `right` is past the piece's own restriction
    double to_end = 0;  // 1 / (the piece's end - a): a trial end's parameter in `right`, by one product
  };

  void from(double a, const Vec<D>& A, From& f) const {
    f.a = a, f.A = A, f.k = piece_index(a), f.chained = 0;
    const Piece<D>& p = pieces[f.k];
    f.to_end = a < p.last ? 1 / (p.last - a) : 0.0;
    restrict_homogeneous<D>(p.h, p.local(a), 1.0, f.right);
  }

  From from(double a, const Vec<D>& A) const {
    From f;
    from(a, A, f);
    return f;
  }

  // The curve over [a, b] as Bézier parts, one per piece it crosses, and their certified
  // bound against the chord from A to B: B is given, or else the last part's end (plain de
  // Casteljau, for trials). The first part is restricted from the From's rest of its piece
  // (de Casteljau once), or is that rest; whole pieces between are read in place; the last,
  // where it is another piece, is that piece restricted.
  struct Trial {
    std::vector<std::span<const Vec<D + 1>>> parts;
    std::vector<Vec<D + 1>> first, last;  // the first and last parts' poles: storage reused
    Vec<D> B;
    // Where the trial is one part inside f's piece, ending before the piece's end: the rest
    // of the piece from the trial's end (the other side of the same de Casteljau split), the
    // next From's `right` if the trial's end becomes the vertex. `rest_end` NaN otherwise.
    std::vector<Vec<D + 1>> rest;
    double rest_end = std::numeric_limits<double>::quiet_NaN();
  };

  // (Trial's spans into f.right stay valid until f is set up again, after the trial's use.)
  void cut(const From& f, double b, Trial& out) const {
    out.parts.clear();
    const std::size_t size = f.right.size();
    const Piece<D>& first = pieces[f.k];
    out.rest_end = std::numeric_limits<double>::quiet_NaN();
    if (b <= first.last || f.k + 1 == pieces.size()) {
      const double v = f.to_end > 0 ? std::min((b - f.a) * f.to_end, 1.0) : 1.0;
      out.first.resize(size);
      if (b < first.last && v > 0 && v < 1) {
        out.rest.resize(size);
        split_homogeneous<D>(std::span<const Vec<D + 1>>(f.right), v, std::span<Vec<D + 1>>(out.first),
                             std::span<Vec<D + 1>>(out.rest));
        out.rest_end = b;
      } else {
        restrict_homogeneous<D>(std::span<const Vec<D + 1>>(f.right), 0.0, v, std::span<Vec<D + 1>>(out.first));
      }
      out.parts.emplace_back(out.first);
    } else {
      out.parts.emplace_back(f.right);
      std::size_t k = f.k + 1;
      for (; k + 1 < pieces.size() && pieces[k].last < b; ++k) out.parts.push_back(pieces[k].h);
      out.last.resize(size);
      restrict_homogeneous<D>(pieces[k].h, 0.0, pieces[k].local(b), std::span<Vec<D + 1>>(out.last));
      out.parts.emplace_back(out.last);
    }
    out.B = project<D>(out.parts.back().back());
  }

  // Where a part's bound is over the tolerance, halving the part (up to 4 times) may show the
  // chord holds after all: the hull terms are loose on long or unevenly parametrised
  // high-degree parts.
  // A start past chained splits adds their rounding (to the first part, which they made).
  // A trial of several parts bounds them from the largest hull bound down, and stops where
  // the next hull bound is no larger than the maximum so far (none after it could raise it):
  // the same maximum, to the bit.
  double certify(const From& f, const Trial& t, const Vec<D>& B) const {
    const Chord<D> chord(f.A, B);
    const auto part_bound = [&](std::size_t i) {
      return chord_deviation_bound<D>(t.parts[i], chord, options.tolerance, 4) + (i == 0 ? f.chained * split_rounding : 0.0);
    };
    if (t.parts.size() == 1) return part_bound(0);
    thread_local std::vector<std::pair<double, std::size_t>> order;
    order.clear();
    for (std::size_t i = 0; i < t.parts.size(); ++i)
      order.emplace_back(chord_hull_bound<D>(t.parts[i], chord) + (i == 0 ? f.chained * split_rounding : 0.0), i);
    std::sort(order.begin(), order.end(), std::greater<>());
    double e = 0;
    for (const auto& [hull, i] : order) {
      if (hull <= e) break;
      e = std::max(e, part_bound(i));
    }
    return e;
  }

  // The certified bound of the chord from (a, A) to (b, B).
  double bound(double a, const Vec<D>& A, double b, const Vec<D>& B) const {
    const From f = from(a, A);
    Trial t;
    cut(f, b, t);
    return certify(f, t, B);
  }

  // The rest of f's piece.
  double f_span(const From& f) const { return pieces[f.k].last - f.a; }

  // The step whose sagitta k |C'|^2 dt^2 / 8 is `aim`, from the curvature at the start of f's
  // piece part (its first three poles), past the piece's end if it comes to that (a step
  // cut at the piece's end made a short first trial, and a correction for the next chord
  // that said nothing of the curvature); `curved` false and the rest of the piece where it
  // is straight there.
  struct Prediction {
    double step;
    bool curved;
  };
  Prediction predicted_step(const From& f, double aim) const {
    const auto& r = f.right;
    const double span = f_span(f);
    if (r.size() < 3 || !(span > 0)) return {span, false};
    const double n = static_cast<double>(r.size() - 1);
    const auto [c, d1, d2] = quotient_rule<D>(r[0], n * (r[1] - r[0]), n * (n - 1) * (r[2] - 2.0 * r[1] + r[0]));
    const double speed2 = dot(d1, d1), across = cross_norm(d1, d2);
    if (!(across > 0 && speed2 > 0)) return {span, false};
    // k |C'|^2 = |C' x C''| / |C'|: dv = sqrt(8 aim |C'| / |C' x C''|).
    const double step = span * std::sqrt(8 * aim * std::sqrt(speed2) / across);
    return std::isfinite(step) && step > 0 ? Prediction{step, true} : Prediction{span, false};
  }

  // The fewest chords over [ta, tb] whose bounds are within the tolerance, greedily: from
  // each vertex the farthest next one whose chord's bound holds (down to `window` of the
  // tolerance, or to the run's end), which for bounds that grow with the chord is the least
  // count (the interval-covering argument). The trial ends come from sqrt(bound) growing
  // about linearly with the step (a chord's sagitta is k ds^2 / 8): predicted_step first,
  // then a model through the last trial, then regula falsi (Illinois) on the bracket. Trials
  // use the parts' own ends; an accepted chord is moved to the vertex's point.
  // Chords are accepted within (1 - 1e-9) tol, so that a wire's joint moved by rounding
  // (wire_tessellation.hpp) keeps them within tol.
  // The run from out's last vertex to tb, appended to out.
  // A run again over the same range (a narrower window) takes its first trials from `guide`,
  // the earlier run's chords (params and bounds, from its vertex guide_from on): the step
  // that reaches the aim is about each chord's length times sqrt(aim tol / its bound), and
  // the new run's vertices drift only a little past the earlier ones, so that this,
  // interpolated between the chords, is a much nearer guess than the curvature's.
  // A retry stops where it can no longer save the vertex: `slack[j]` estimates how much
  // farther the earlier run's chords j to N - 2 could have reached (each chord's length times
  // sqrt(retry_window tol / its bound) - 1, the sagitta's growth), and where the retry's lead
  // over the earlier vertices plus give_up_margin times that (times the lead's pace so far,
  // where it beats the estimate) stays short of the earlier run's last chord, it stops short
  // of tb. On the real files' edges this halves the retries' trials and loses about one
  // saved vertex in 25 (a retry that gains more than twice the estimate).
  struct Guide {
    const std::vector<double>& params;
    const std::vector<double>& bounds;
    std::size_t first;
    std::span<const double> slack;
    double last_chord;
  };
  static constexpr double retry_window = 0.9997, give_up_margin = 2;
  // A retry places the whole run again, at about 1.4 trials a chord in its narrow window, to
  // save one vertex: past 32 chords that is under 3% of the run's for as much work as the
  // run. On the real files at 1e-4 the retries of longer runs took 9% of the time and saved
  // 0.09% of the points.
  static constexpr std::size_t retry_most_chords = 32;

  // Whether a retry guided by g, at lo after j chords, can no longer save the vertex.
  static bool cannot_save(const Guide& g, std::size_t j, double lo) {
    if (j >= g.slack.size()) return true;  // as many chords as the earlier run, short of its end
    const double lead = lo - g.params[g.first + j], rest = g.slack[j], so_far = g.slack[0] - rest;
    const double pace = so_far > 0 && lead > so_far ? lead / so_far : 1.0;
    return lead + give_up_margin * pace * rest < g.last_chord;
  }

  static constexpr int chain_depth = 8;  // the longest chain of splits before a fresh restriction
  void run(double tb, Tessellation<D>& out, double window = 0.99, const Guide* guide = nullptr) const {
    // Trials aim at the middle of the accepted window [window tol, tol].
    const double aim = 0.5 * (1 + window);
    const double tol = options.tolerance * (1 - 1e-9), target = std::sqrt(aim * tol);
    const std::size_t start = out.params.size();
    const double ta = out.params.back();
    From& f = from_scratch();
    from(ta, out.points.back(), f);
    Trial& trial = trial_scratch();
    const auto append = [&](double t, const Vec<D>& p, double e) {
      out.params.push_back(t);
      out.points.push_back(p);
      out.deviation_bounds.push_back(e);
    };
    // The whole run as one chord first: a bound need not grow with the chord (a fold along a
    // long chord's line deviates from it less than from a short one), and a greedy search
    // from a large curvature at the start would not find that one chord. Its middle point
    // farther than tol from the chord rules it out at once. (A retry's first run took more
    // than this one chord, from the same start: the same test would fail again.)
    if (const Vec<D> B = point(tb); !guide && distance_to_segment(vertex(0.5 * (ta + tb)), out.points.back(), B) <= tol) {
      cut(f, tb, trial);
      if (const double e = certify(f, trial, B); e <= tol) return append(tb, B, e);
    }
    // The last chords' steps to the aim over their predictions: neighbouring chords see about
    // the same error of the curvature model, changing smoothly along the curve, so the next
    // first trial is corrected by it, extrapolated linearly from the last two. (Each accepted
    // chord's bound lies anywhere in the window: the step that would have met the aim,
    // sqrt(aim tol / bound) times it, not the step itself. Without the aim and the trend, a
    // first trial repeated the last chord's bound, out of the window where that was near its
    // edge, and fell about 2% short where the curvature grew along the curve.)
    double correction = 1, earlier_correction = 1;
    int corrections = 0;  // consecutive chords with a correction (from a curvature)
    std::size_t at = guide ? guide->first : 0;  // the guide's chord at the vertex
    while (f.a < tb) {
      if (out.params.size() - start > options.max_points) return;  // the caller reports the count
      const double a = f.a;
      double lo = a, g_lo = -target, hi = tb, g_hi = 0;  // g = sqrt(bound) - target
      bool bracketed = false;
      double e_lo = 0;
      Vec<D> B_lo, B_trial;
      // (tb itself, not min(x, tb): the run's end may be -0.0, which min would not return.)
      const auto upto_end = [tb](double x) { return x < tb ? x : tb; };
      const auto [predicted, curved] = predicted_step(f, aim * tol);
      const double corrected = corrections >= 2 ? std::clamp(2 * correction - earlier_correction, 0.25, 4.0) : correction;
      double x = upto_end(a + corrected * predicted);
      if (guide) {
        // The earlier run's chord i holding a, and its next one (not the run's last chord,
        // whose bound says nothing of the step).
        const auto& gp = guide->params;
        while (at + 2 < gp.size() && gp[at + 1] <= a) ++at;
        if (at + 2 < gp.size()) {
          const auto reach = [&](std::size_t i) { return (gp[i + 1] - gp[i]) * std::sqrt(aim * tol / guide->bounds[i]); };
          const double u = (a - gp[at]) / (gp[at + 1] - gp[at]);
          const double step = at + 3 < gp.size() ? (1 - u) * reach(at) + u * reach(at + 1) : reach(at);
          if (step > 0 && std::isfinite(step)) x = upto_end(a + step);
        }
      }
      int kept = 0;  // Illinois: which end of the bracket stayed last (-1 lo, 1 hi)
      // sqrt(bound) = alpha d + beta d^2 for a step d: alpha from the curvature at a (the
      // prediction), beta from a trial of step d1 (root sqrt(e1)); the bound grows faster than
      // the sagitta's d^2 where the curvature grows or the hull terms take over. The step
      // where the model reaches the target, or the linear model's without a curvature.
      const double alpha = curved ? target / predicted : 0.0;
      const auto model_step = [&](double d1, double root) {
        const double beta = (root - alpha * d1) / (d1 * d1), disc = alpha * alpha + 4 * beta * target;
        if (!(alpha > 0) || !(disc > 0)) return d1 * target / root;
        return 2 * target / (alpha + std::sqrt(disc));
      };
      for (int k = 0; k < 60; ++k) {
        if (!(x > a)) x = std::nextafter(a, tb);
        cut(f, x, trial);
        const double e = certify(f, trial, trial.B);
        if (e <= tol) {
          lo = x, e_lo = e, B_trial = trial.B;
          if (x == tb || e >= window * tol) break;
          g_lo = std::sqrt(e) - target;  // (not before: most trials end the search)
          if (kept == -1) g_hi *= 0.5;
          kept = -1;
        } else {
          hi = x, g_hi = std::sqrt(e) - target, bracketed = true;
          if (kept == 1) g_lo *= 0.5;
          kept = 1;
        }
        if (bracketed && !(hi - lo > 1e-12 * (std::abs(hi) + std::abs(lo)))) break;
        if (!bracketed) {
          // The model through the last acceptable trial, or twice as far where the bound is
          // still about 0. Where the model sees no room past lo (its curvature term is off, as
          // on a nearly straight stretch), the linear model: sqrt(bound) in proportion to the step.
          const double d = lo - a, root = g_lo + target;
          x = root > 1e-3 * target ? a + model_step(d, root) : a + 2 * d;
          if (!(x > lo + 1e-3 * d)) x = a + d * target / root;
          x = upto_end(std::max(x, lo + 1e-3 * d));
        } else if (lo == a) {
          x = a + std::min(0.999 * (hi - a), model_step(hi - a, g_hi + target));  // nothing acceptable yet
        } else {
          x = lo - g_lo * (hi - lo) / (g_hi - g_lo);
          if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);
        }
      }
      // The vertex is the accepted trial's end (its part's last pole, de Casteljau), but at the
      // run's end the kernel's point, which may differ by rounding: a point's distance to
      // [A, B] changes by at most |B - B'| when B moves to B'. Where that tips it over, it is
      // certified again, and if it still fails, halved towards a until a chord holds (below
      // the rounding floor, which tessellate refuses, none would).
      if (lo > a) {
        B_lo = lo == tb ? point(tb) : B_trial;
        e_lo += distance(B_lo, B_trial);
        if (e_lo > tol) {
          cut(f, lo, trial);
          e_lo = certify(f, trial, B_lo);
        }
      }
      for (double b = lo > a ? lo : a + 0.5 * (hi - a); !(lo > a && e_lo <= tol);) {
        trial.rest_end = std::numeric_limits<double>::quiet_NaN();
        b = a + 0.5 * (b - a);
        if (!(b > a)) throw Error("tolerance = " + fmt_number(tol) + ": no chord from t = " + fmt_number(a) + " holds it");
        lo = b, B_lo = vertex(b), e_lo = bound(a, f.A, b, B_lo);
      }
      if (lo < tb && curved && e_lo > 0) {
        earlier_correction = correction;
        correction = std::clamp((lo - a) / predicted * std::sqrt(aim * tol / e_lo), 0.25, 4.0);
        ++corrections;
      } else {
        corrections = 0;
      }
      append(lo, B_lo, e_lo);
      if (guide && lo < tb && cannot_save(*guide, out.params.size() - start, lo)) return;
      // The next start: the accepted trial's other side where it has one (no restriction of
      // its own), to a chain of chain_depth splits, the piece restricted afresh otherwise
      // (each split adds its rounding to the poles).
      if (trial.rest_end == lo && f.chained < chain_depth) {
        f.a = lo, f.A = B_lo, f.to_end = 1 / (pieces[f.k].last - lo);
        f.right.swap(trial.rest);
        trial.rest_end = std::numeric_limits<double>::quiet_NaN();
        ++f.chained;
      } else {
        from(lo, B_lo, f);
      }
    }
  }

  // Scratch reused by every run, and by the next tessellation on this thread.
  static From& from_scratch() {
    thread_local From f;
    return f;
  }
  static Trial& trial_scratch() {
    thread_local Trial t;
    return t;
  }
};

void check_positive(const char* name, double x) {
  if (!(std::isfinite(x) && x > 0)) throw Error(std::string(name) + " = " + fmt_number(x) + " must be finite and > 0");
}

template <int D>
double angle_deg(const Vec<D>& a, const Vec<D>& b, const Vec<D>& c) {
  const Vec<D> u = b - a, v = c - b;
  const double nu = norm(u), nv = norm(v);
  if (!(nu > 0 && nv > 0)) return 0;
  return std::atan2(cross_norm(u, v), dot(u, v)) * 180 / std::numbers::pi;
}

}  // namespace

template <int D>
double chord_bound(const BSpline<D>& curve, double a, double b, const Vec<D>& A, const Vec<D>& B, double refine_above) {
  if (!(a < b) || !curve.domain().contains(a) || !curve.domain().contains(b))
    throw Error("[a, b] = [" + fmt_number(a) + ", " + fmt_number(b) + "] must be an interval inside the domain");
  const TessellationOptions options;
  const Tessellator<D> tess(curve, options);
  const auto f = tess.from(a, A);
  typename Tessellator<D>::Trial trial;
  tess.cut(f, b, trial);
  double e = 0;
  const Chord<D> chord(A, B);
  for (const auto& part : trial.parts) e = std::max(e, chord_deviation_bound<D>(part, chord, refine_above, 4));
  return e;
}

template <int D>
double optimal_segment_count(const BSpline<D>& curve, double tolerance) {
  check_positive("tolerance", tolerance);
  const BezierPieces<D> pieces(curve);
  return sqrt_curvature_integral(pieces.list, 1e-8) / std::sqrt(8 * tolerance);
}

template <int D>
Tessellation<D> tessellate(const BSpline<D>& curve, const TessellationOptions& options) {
  check_positive("tolerance", options.tolerance);
  if (options.max_angle_deg) check_positive("max_angle_deg", *options.max_angle_deg);
  if (options.max_length) check_positive("max_length", *options.max_length);
  if (options.min_points > options.max_points)
    throw Error("min_points = " + std::to_string(options.min_points) + " is above max_points = " +
                std::to_string(options.max_points));
  // Below the rounding of the coordinates no bound can certify a chord.
  double coordinate = 0;
  for (const auto& p : curve.poles())
    for (double x : p.c) coordinate = std::max(coordinate, std::abs(x));
  const double floor = 64 * std::numeric_limits<double>::epsilon() * coordinate * (curve.degree() + 2);
  if (options.tolerance <= floor)
    throw Error("tolerance = " + fmt_number(options.tolerance) + " is below what doubles resolve at these coordinates (" +
                fmt_number(floor) + ")");
  const Tessellator<D> tess(curve, options);
  const Domain dom = curve.domain();
  // Scratch kept for the next tessellation on this thread: the placement grows `work`, which
  // is copied out at its exact size.
  thread_local std::vector<double> forced, slack;
  thread_local Tessellation<D> work, retry;
  // Forced vertices: the ends, knots of multiplicity >= degree, cusps.
  forced.assign(1, dom.first);
  for (const auto& [t, m] : curve.interior_knots())
    if (m >= curve.degree()) forced.push_back(t);
  for (double t : cusps(tess.pieces))
    if (t > dom.first && t < dom.last) forced.push_back(t);
  forced.push_back(dom.last);
  std::sort(forced.begin(), forced.end());
  forced.erase(std::unique(forced.begin(), forced.end()), forced.end());
  // Over max_points, the message says how many points the tolerance would need: about N*
  // and one per run.
  const auto too_many = [&] {
    const double needed = optimal_segment_count(curve, options.tolerance) + static_cast<double>(forced.size());
    return Error("tolerance = " + fmt_number(options.tolerance) + " needs about " + fmt_number(std::ceil(needed)) +
                 " points, above max_points = " + std::to_string(options.max_points));
  };
  work.params.assign(1, dom.first);
  work.points.assign(1, tess.point(dom.first));
  work.deviation_bounds.clear();
  work.forced.assign(1, 0);
  for (std::size_t r = 0; r + 1 < forced.size(); ++r) {
    const std::size_t start = work.params.size();
    tess.run(forced[r + 1], work);
    if (work.params.size() > options.max_points) throw too_many();
    // Each chord of the 0.99 window may be up to 0.5% shorter than it could be: where the
    // last chord is shorter than that slack, the run again with a window of 0.9997, guided by
    // this one's chords, may save its vertex (unless the estimated slack, Guide, is less than
    // half the last chord, or the retry finds it cannot). Not past retry_most_chords.
    const std::size_t chords = work.params.size() - start;
    const double run_length = forced[r + 1] - forced[r], last = work.params.back() - work.params[work.params.size() - 2];
    using Guide = typename Tessellator<D>::Guide;
    if (chords >= 2 && chords <= Tessellator<D>::retry_most_chords && last <= 0.006 * run_length) {
      slack.assign(chords, 0.0);
      for (std::size_t j = chords - 1; j-- > 0;) {
        const std::size_t i = start - 1 + j;
        const double reach = std::sqrt(Tessellator<D>::retry_window * options.tolerance / work.deviation_bounds[i]);
        slack[j] = slack[j + 1] + (work.params[i + 1] - work.params[i]) * (reach - 1);
      }
      if (!(Tessellator<D>::give_up_margin * slack[0] < last)) {
        retry.params.assign(1, forced[r]);
        retry.points.assign(1, work.points[start - 1]);
        retry.deviation_bounds.clear();
        const Guide guide{work.params, work.deviation_bounds, start - 1, slack, last};
        tess.run(forced[r + 1], retry, Tessellator<D>::retry_window, &guide);
        if (retry.params.back() == forced[r + 1] && retry.params.size() - 1 < chords) {
          work.params.resize(start), work.points.resize(start), work.deviation_bounds.resize(start - 1);
          work.params.insert(work.params.end(), retry.params.begin() + 1, retry.params.end());
          work.points.insert(work.points.end(), retry.points.begin() + 1, retry.points.end());
          work.deviation_bounds.insert(work.deviation_bounds.end(), retry.deviation_bounds.begin(),
                                       retry.deviation_bounds.end());
        }
      }
    }
    work.forced.push_back(work.params.size() - 1);
  }
  Tessellation<D> out;
  out.params.assign(work.params.begin(), work.params.end());
  out.points.assign(work.points.begin(), work.points.end());
  out.deviation_bounds.assign(work.deviation_bounds.begin(), work.deviation_bounds.end());
  out.forced.assign(work.forced.begin(), work.forced.end());
  std::vector<double>& params = out.params;
  std::vector<Vec<D>>& points = out.points;
  std::vector<double>& bounds = out.deviation_bounds;
  // The optional limits and the minimum count split chords at their middle parameter until
  // they hold; each new chord is certified afresh.
  const auto split = [&](std::size_t i) {
    const double m = 0.5 * (params[i] + params[i + 1]);
    params.insert(params.begin() + static_cast<std::ptrdiff_t>(i + 1), m);
    points.insert(points.begin() + static_cast<std::ptrdiff_t>(i + 1), tess.vertex(m));
    bounds.insert(bounds.begin() + static_cast<std::ptrdiff_t>(i + 1), 0.0);
    for (auto& f : out.forced)
      if (f > i) ++f;
    for (std::size_t k = i; k <= i + 1; ++k) bounds[k] = tess.bound(params[k], points[k], params[k + 1], points[k + 1]);
  };
  const auto is_forced = [&](std::size_t i) { return std::binary_search(out.forced.begin(), out.forced.end(), i); };
  for (bool changed = true; changed && params.size() < options.max_points;) {
    changed = false;
    for (std::size_t i = 0; i + 1 < params.size() && params.size() < options.max_points; ++i) {
      const Vec<D> a = points[i], b = points[i + 1];
      if (options.max_length && distance(a, b) > *options.max_length) {
        split(i);
        changed = true;
      } else if (options.max_angle_deg && i > 0 && !is_forced(i) &&
                 angle_deg(points[i - 1], a, b) > *options.max_angle_deg) {
        split(i);
        split(i - 1);
        changed = true;
      }
    }
  }
  while (params.size() < options.min_points) {
    std::size_t widest = 0;
    for (std::size_t i = 1; i + 1 < params.size(); ++i)
      if (params[i + 1] - params[i] > params[widest + 1] - params[widest]) widest = i;
    split(widest);
  }
  out.max_deviation = *std::max_element(out.deviation_bounds.begin(), out.deviation_bounds.end());
  return out;
}

template double chord_bound<2>(const BSpline<2>&, double, double, const Vec<2>&, const Vec<2>&, double);
template double chord_bound<3>(const BSpline<3>&, double, double, const Vec<3>&, const Vec<3>&, double);
template double optimal_segment_count<2>(const BSpline<2>&, double);
template double optimal_segment_count<3>(const BSpline<3>&, double);
template Tessellation<2> tessellate<2>(const BSpline<2>&, const TessellationOptions&);
template Tessellation<3> tessellate<3>(const BSpline<3>&, const TessellationOptions&);

}  // namespace castel
