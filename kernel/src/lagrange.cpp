#include "castel/lagrange.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numeric>
#include <string>

#include "castel/error.hpp"
#include "castel/format.hpp"
#include "castel/limits.hpp"
#include "castel/validation.hpp"

namespace castel {

namespace {

/// Indices of `nodes` in increasing order of value (stable: equal values keep their order).
std::vector<std::size_t> increasing_order(const std::vector<double>& nodes) {
  std::vector<std::size_t> order(nodes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t l, std::size_t r) { return nodes[l] < nodes[r]; });
  return order;
}

/// What every interpolation here needs: >= 2 finite, pairwise distinct nodes and one finite
/// value per node.
template <int D>
void check_interpolation_data(const std::vector<double>& nodes, const std::vector<Vec<D>>& values) {
  if (nodes.size() < 2)
    throw Error("nodes: at least 2 are needed, got " + std::to_string(nodes.size()));
  if (values.size() != nodes.size())
    throw Error("values: " + std::to_string(nodes.size()) + " are needed, one per node, got " +
                std::to_string(values.size()));
  for (std::size_t i = 0; i < nodes.size(); ++i) check_finite(nodes[i], fmt_index("nodes", i));
  check_points(values, 2, "values");
  const std::vector<std::size_t> order = increasing_order(nodes);
  for (std::size_t s = 1; s < order.size(); ++s) {
    const std::size_t earlier = order[s - 1], later = order[s];
    if (nodes[earlier] == nodes[later])
      throw Error(fmt_index("nodes", later) + " = " + fmt_number(nodes[later]) + " duplicates " +
                  fmt_index("nodes", earlier) + ": interpolation nodes must be distinct");
  }
}

template <int D>
void check_result(const Vec<D>& p, double t, const char* what) {
  if (!is_finite(p))
    throw Error("t = " + fmt_number(t) + ": the " + what + " overflows double precision");
}

/// The nodes in Leja order: each next node maximises the product of its distances to those
/// before it, starting from the node farthest from the centre. It keeps the Newton form's
/// coefficients and partial products tame (Reichel 1990, "Newton interpolation at Leja
/// points", BIT 30). Log-sums, so that the products cannot overflow.
std::vector<std::size_t> leja_order(const std::vector<double>& nodes) {
  const auto [lo, hi] = std::minmax_element(nodes.begin(), nodes.end());
  const double centre = *lo / 2 + *hi / 2;
  std::vector<std::size_t> order;
  std::vector<bool> taken(nodes.size(), false);
  std::vector<double> log_product(nodes.size(), 0.0);  // sum over taken k of log|x_j - x_k|
  std::size_t next = 0;
  for (std::size_t j = 1; j < nodes.size(); ++j)
    if (std::fabs(nodes[j] - centre) > std::fabs(nodes[next] - centre)) next = j;
  while (true) {
    order.push_back(next);
    taken[next] = true;
    if (order.size() == nodes.size()) return order;
    std::size_t best = nodes.size();
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      if (taken[j]) continue;
      log_product[j] += std::log(std::fabs(nodes[j] - nodes[next]));
      if (best == nodes.size() || log_product[j] > log_product[best]) best = j;
    }
    next = best;
  }
}

/// |p - q| without overflow in squaring, for the large values a bad conversion can give.
template <int D>
double safe_distance(const Vec<D>& p, const Vec<D>& q) {
  const Vec<D> d = p - q;
  const double m = max_abs(d);
  if (!(m > 0) || !std::isfinite(m)) return m;
  return m * norm(d / m);
}

/// x with 3 significant digits, for sentences meant to be read rather than parsed.
std::string fmt_short(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 3);
  return std::string(buf, r.ptr);
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Barycentric form

template <int D>
Lagrange<D>::Lagrange(std::vector<double> nodes, std::vector<Vec<D>> values)
    : nodes_(std::move(nodes)), values_(std::move(values)) {
  check_interpolation_data(nodes_, values_);
  if (nodes_.size() > max_lagrange_nodes)
    throw Error("nodes: " + std::to_string(nodes_.size()) + " exceed castel's limit of " +
                std::to_string(max_lagrange_nodes) + " for a Lagrange interpolant (its weights cost O(n^2)); "
                "interpolate with a spline instead");
  const auto [lo, hi] = std::minmax_element(nodes_.begin(), nodes_.end());
  first_ = *lo;
  last_ = *hi;

  // Each factor is divided by the capacity (b - a) / 4 of [a, b], so that the products
  // neither overflow nor underflow for large n (Berrut & Trefethen 2004).
  const double inverse_capacity = 4.0 / (last_ - first_);
  const std::size_t count = nodes_.size();
  weights_.assign(count, 1.0);
  for (std::size_t j = 0; j < count; ++j) {
    double product = 1.0;
    for (std::size_t k = 0; k < count; ++k)
      if (k != j) product *= (nodes_[j] - nodes_[k]) * inverse_capacity;
    weights_[j] = 1.0 / product;
    if (!std::isfinite(weights_[j]) || weights_[j] == 0.0)
      throw Error("nodes: the barycentric weights of " + std::to_string(count) + " nodes on [" +
                  fmt_number(first_) + ", " + fmt_number(last_) +
                  "] overflow or underflow double precision");
  }

  // Near node i the divided difference (g(x_i) - c) / (x_i - t) loses about
  // log(gap_i / |t - x_i|) digits, and the identity sum_j w_j g(x_j) = 0 loses about
  // log(max |w| / |w_i|): use the identity where it loses less.
  double heaviest = 0;
  for (double w : weights_) heaviest = std::fmax(heaviest, std::fabs(w));
  const std::vector<std::size_t> order = increasing_order(nodes_);
  identity_radius_.assign(count, 0.0);
  for (std::size_t s = 0; s < count; ++s) {
    double gap = INFINITY;
    if (s > 0) gap = std::fmin(gap, nodes_[order[s]] - nodes_[order[s - 1]]);
    if (s + 1 < count) gap = std::fmin(gap, nodes_[order[s + 1]] - nodes_[order[s]]);
    identity_radius_[order[s]] = gap * (std::fabs(weights_[order[s]]) / heaviest);
  }
}

template <int D>
std::size_t Lagrange<D>::nearest_node(double t) const {
  std::size_t nearest = 0;
  for (std::size_t j = 1; j < nodes_.size(); ++j)
    if (std::fabs(t - nodes_[j]) < std::fabs(t - nodes_[nearest])) nearest = j;
  return nearest;
}

// mu_j = lambda_j (t - x_i) = w_j (t - x_i) / (t - x_j) for the nearest node i: the common
// factor (t - x_i) cancels, and keeps every |mu_j| <= |w_j|, even when t is within a
// rounding error of x_i. At t == x_i, mu_j = 0 for j != i.
template <int D>
std::vector<double> Lagrange<D>::scaled_lambdas(double t, std::size_t nearest) const {
  std::vector<double> mu(nodes_.size());
  for (std::size_t j = 0; j < nodes_.size(); ++j)
    mu[j] = j == nearest ? weights_[j] : weights_[j] * ((t - nodes_[nearest]) / (t - nodes_[j]));
  return mu;
}

// The factor that turns sum_j mu_j g(x_j) into g(t), for g of degree <= n. Inside the domain
// it is 1 / sum_j mu_j (second, "true" barycentric formula); outside it is the node
// polynomial l(t) / (t - x_i), in the capacity-scaled units of the weights: the first
// formula, backward stable for every t, whereas the second's error bound grows with the
// Lebesgue function, which is large outside (Higham 2004, "The numerical stability of
// barycentric Lagrange interpolation", IMA J. Numer. Anal. 24). Inside, too, the first
// formula is taken where sum_j mu_j cancels to below 1e-8 of sum_j |mu_j|: badly spread
// nodes, where the second would divide by rounding noise.
template <int D>
double Lagrange<D>::normaliser(double t, std::size_t nearest, const std::vector<double>& mu) const {
  if (t >= first_ && t <= last_) {
    double sum = 0, magnitude = 0;
    for (double m : mu) sum += m, magnitude += std::fabs(m);
    if (std::fabs(sum) > 1e-8 * magnitude) return 1.0 / sum;
  }
  const double inverse_capacity = 4.0 / (last_ - first_);
  double product = 1.0;
  for (std::size_t j = 0; j < nodes_.size(); ++j)
    if (j != nearest) product *= (t - nodes_[j]) * inverse_capacity;
  return product;
}

template <int D>
Vec<D> Lagrange<D>::evaluate(double t, Extrapolation policy) const {
  t = apply_extrapolation(t, first_, last_, policy);
  const std::size_t nearest = nearest_node(t);
  if (t == nodes_[nearest]) return values_[nearest];
  const std::vector<double> mu = scaled_lambdas(t, nearest);
  Vec<D> sum{};
  for (std::size_t j = 0; j < nodes_.size(); ++j) sum += mu[j] * values_[j];
  const Vec<D> p = sum * normaliser(t, nearest, mu);
  check_result(p, t, "interpolant");
  return p;
}

// Derivatives by the Schneider-Werner recursion, generalised to any order (Schneider &
// Werner 1986, "Some new aspects of rational interpolation", Math. Comp. 47; Berrut &
// Trefethen 2004). With g_0(z) = p(z) and
// g_m(z) = p[t, ..(m times).., t, z] = (g_{m-1}(z) - g_{m-1}(t)) / (z - t), each g_m is a
// polynomial of degree n - m, so the barycentric formula reproduces it, and
// g_m(t) = p^(m)(t) / m!.
// At (or very near) the node x_i, g_m(x_i) comes instead from sum_j w_j q(x_j) = 0, which
// holds for every polynomial q of degree < n (it is the x^n coefficient of q's
// interpolant): g_m(x_i) = -sum_{j != i} w_j g_m(x_j) / w_i. For m = 1 this is the
// "negative sum trick" of the differentiation matrix (Baltensperger & Trummer 2003,
// "Spectral differencing with a twist", SIAM J. Sci. Comput. 24).
template <int D>
std::vector<Vec<D>> Lagrange<D>::derivatives(double t, int k, Extrapolation policy) const {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
  t = apply_extrapolation(t, first_, last_, policy);
  std::vector<Vec<D>> d(static_cast<std::size_t>(k) + 1);  // zero beyond the degree
  const std::size_t count = nodes_.size();
  const std::size_t i = nearest_node(t);
  const std::vector<double> mu = scaled_lambdas(t, i);
  const double normalise = normaliser(t, i, mu);
  const bool use_identity = std::fabs(t - nodes_[i]) <= identity_radius_[i];

  auto reproduce_at_t = [&](const std::vector<Vec<D>>& g) {
    Vec<D> sum{};
    for (std::size_t j = 0; j < count; ++j) sum += mu[j] * g[j];
    return sum * normalise;
  };

  std::vector<Vec<D>> g = values_;  // g_m(x_j), starting with g_0(x_j) = y_j
  Vec<D> taylor = t == nodes_[i] ? values_[i] : reproduce_at_t(g);  // p^(m)(t) / m!
  d[0] = taylor;
  double factorial = 1.0;
  const int highest = std::min(k, degree());
  for (int m = 1; m <= highest; ++m) {
    Vec<D> others{};  // sum_{j != i} w_j g_m(x_j)
    for (std::size_t j = 0; j < count; ++j) {
      if (j == i) continue;
      g[j] = (g[j] - taylor) / (nodes_[j] - t);
      others += weights_[j] * g[j];
    }
    g[i] = use_identity ? -others / weights_[i] : (g[i] - taylor) / (nodes_[i] - t);
    taylor = reproduce_at_t(g);
    factorial *= m;
    d[static_cast<std::size_t>(m)] = taylor * factorial;
  }
  for (const Vec<D>& v : d) check_result(v, t, "interpolant or one of its derivatives");
  return d;
}

template class Lagrange<2>;
template class Lagrange<3>;
static_assert(DifferentiableCurve<Lagrange<2>> && DifferentiableCurve<Lagrange<3>>);

// ---------------------------------------------------------------------------------------
// Newton form and Neville's scheme

template <int D>
Vec<D> NewtonForm<D>::evaluate(double t) const {
  check_finite(t, "t");
  if (coefficients.empty() || coefficients.size() != nodes.size())
    throw Error("NewtonForm: " + std::to_string(nodes.size()) +
                " nodes need as many coefficients, got " + std::to_string(coefficients.size()));
  Vec<D> p = coefficients.back();
  for (std::size_t k = nodes.size() - 1; k-- > 0;) p = p * (t - nodes[k]) + coefficients[k];
  check_result(p, t, "Newton form");
  return p;
}

template <int D>
NewtonForm<D> newton_form(const std::vector<double>& nodes, const std::vector<Vec<D>>& values) {
  check_interpolation_data(nodes, values);
  // In place, column by column of the divided-difference table: after level m,
  // c[i] = y[x_{i-m}, ..., x_i] for i >= m.
  std::vector<Vec<D>> c = values;
  const std::size_t n = nodes.size() - 1;
  for (std::size_t m = 1; m <= n; ++m)
    for (std::size_t i = n; i >= m; --i) c[i] = (c[i] - c[i - 1]) / (nodes[i] - nodes[i - m]);
  return {nodes, std::move(c)};
}

template <int D>
Vec<D> neville(const std::vector<double>& nodes, const std::vector<Vec<D>>& values, double t) {
  check_interpolation_data(nodes, values);
  check_finite(t, "t");
  // After level m, p[i] interpolates at x_i, ..., x_{i+m}.
  std::vector<Vec<D>> p = values;
  const std::size_t n = nodes.size() - 1;
  for (std::size_t m = 1; m <= n; ++m)
    for (std::size_t i = 0; i + m <= n; ++i)
      p[i] = ((t - nodes[i + m]) * p[i] + (nodes[i] - t) * p[i + 1]) / (nodes[i] - nodes[i + m]);
  check_result(p[0], t, "Neville interpolant");
  return p[0];
}

template struct NewtonForm<2>;
template struct NewtonForm<3>;
template NewtonForm<2> newton_form<2>(const std::vector<double>&, const std::vector<Vec<2>>&);
template NewtonForm<3> newton_form<3>(const std::vector<double>&, const std::vector<Vec<3>>&);
template Vec<2> neville<2>(const std::vector<double>&, const std::vector<Vec<2>>&, double);
template Vec<3> neville<3>(const std::vector<double>&, const std::vector<Vec<3>>&, double);

// ---------------------------------------------------------------------------------------
// Chebyshev nodes

std::vector<double> chebyshev_nodes(int count, double a, double b, ChebyshevKind kind) {
  const int min_count = kind == ChebyshevKind::first ? 1 : 2;
  if (count < min_count)
    throw Error("count = " + std::to_string(count) + " must be >= " + std::to_string(min_count) +
                " for Chebyshev nodes of the " +
                (kind == ChebyshevKind::first ? "first" : "second") + " kind");
  if (!std::isfinite(a) || !std::isfinite(b) || !(a < b))
    throw Error("Chebyshev nodes need a finite interval a < b, got [" + fmt_number(a) + ", " +
                fmt_number(b) + "]");
  // -cos(theta) written as sin(pi/2 - theta): exactly symmetric about 0 and increasing.
  // First kind: theta_k = (2k + 1) pi / (2 count); second: theta_k = k pi / (count - 1).
  const double pi = std::acos(-1.0);
  const double mid = a / 2 + b / 2, half = b / 2 - a / 2;  // no overflow near DBL_MAX
  std::vector<double> x(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    const double xi = kind == ChebyshevKind::first
                          ? std::sin(pi * (2 * k + 1 - count) / (2.0 * count))
                          : std::sin(pi * (2 * k - (count - 1)) / (2.0 * (count - 1)));
    x[static_cast<std::size_t>(k)] = std::clamp(mid + half * xi, a, b);
  }
  if (kind == ChebyshevKind::second) {
    x.front() = a;
    x.back() = b;
  }
  return x;
}

// ---------------------------------------------------------------------------------------
// Conversion to Bezier

template <int D>
LagrangeToBezier<D> to_bezier(const Lagrange<D>& interpolant) {
  const double a = interpolant.domain().first, b = interpolant.domain().last;
  const std::vector<double>& x = interpolant.nodes();
  const std::vector<Vec<D>>& y = interpolant.values();
  if (x.size() - 1 > static_cast<std::size_t>(max_degree))
    throw Error("to_bezier: the interpolant of " + std::to_string(x.size()) + " nodes has degree " +
                std::to_string(x.size() - 1) + ", more than castel's largest degree, " + std::to_string(max_degree));
  // The Newton form in Leja order: in increasing order its Horner scheme loses up to 7 more
  // digits at 41 Chebyshev nodes (measured 2e2 against 8e-6).
  std::vector<double> leja_x;
  std::vector<Vec<D>> leja_y;
  for (std::size_t j : leja_order(x)) {
    leja_x.push_back(x[j]);
    leja_y.push_back(y[j]);
  }
  const NewtonForm<D> newton = newton_form(leja_x, leja_y);
  const std::vector<double>& xn = newton.nodes;
  const std::size_t n = x.size() - 1;

  // Horner's scheme on the Newton form, in the Bernstein basis of [a, b]: q <- q (t - x_k)
  // + c_k, where t - x_k = (a - x_k)(1 - u) + (b - x_k) u, and for a Bernstein polynomial
  // q of degree m, (1 - u) B_{i,m} = (m+1-i)/(m+1) B_{i,m+1}, u B_{i,m} = (i+1)/(m+1)
  // B_{i+1,m+1}. A constant adds to every Bernstein coefficient (they sum to 1).
  std::vector<Vec<D>> q{newton.coefficients[n]};
  for (std::size_t k = n; k-- > 0;) {
    const double alpha = a - xn[k], beta = b - xn[k];
    const std::size_t m = q.size() - 1;
    std::vector<Vec<D>> r(m + 2);
    for (std::size_t i = 0; i <= m + 1; ++i) {
      Vec<D> term{};
      if (i <= m) term += (static_cast<double>(m + 1 - i) * alpha) * q[i];
      if (i >= 1) term += (static_cast<double>(i) * beta) * q[i - 1];
      r[i] = term / static_cast<double>(m + 1) + newton.coefficients[k];
    }
    q = std::move(r);
  }

  auto make_curve = [&]() {
    try {
      return Bezier<D>(std::move(q));
    } catch (const Error& e) {
      throw Error("to_bezier: the Bernstein coefficients of the degree-" + std::to_string(n) +
                  " interpolant are not representable: " + e.what());
    }
  };
  LagrangeToBezier<D> result{make_curve(), a, b, 0.0, 0.0, 0.0, false, {}};

  const double length = b - a;
  auto parameter_of = [&](double u) { return std::clamp(a + u * length, a, b); };
  double node_error = 0;
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double u = std::clamp((x[j] - a) / length, 0.0, 1.0);
    node_error = std::fmax(node_error, safe_distance(result.curve.evaluate(u), y[j]));
  }
  double sampled_error = node_error;
  const std::size_t samples = 20 * n + 1;
  for (std::size_t s = 0; s < samples; ++s) {
    const double u = static_cast<double>(s) / static_cast<double>(samples - 1);
    sampled_error = std::fmax(sampled_error, safe_distance(result.curve.evaluate(u),
                                                           interpolant.evaluate(parameter_of(u))));
  }

  Vec<D> lo = y[0], hi = y[0];
  for (const Vec<D>& v : y)
    for (int c = 0; c < D; ++c) {
      lo[c] = std::fmin(lo[c], v[c]);
      hi[c] = std::fmax(hi[c], v[c]);
    }
  const double diagonal = safe_distance(hi / 2, lo / 2) * 2;
  result.max_node_error = node_error;
  result.max_sampled_error = sampled_error;
  // An overflowing de Casteljau step gives an infinite error: report it as such, not NaN.
  result.relative_error =
      std::isfinite(sampled_error) ? sampled_error / (diagonal > 0 ? diagonal : 1.0) : INFINITY;
  result.ill_conditioned = !(result.relative_error <= 1e-10);
  if (result.ill_conditioned)
    result.warning = "conversion of a degree-" + std::to_string(n) +
                     " Lagrange interpolant to Bezier is ill-conditioned: error " +
                     fmt_short(result.relative_error) + " relative to the curve size (" +
                     fmt_short(sampled_error) + " absolute, " + fmt_short(node_error) +
                     " at the nodes)";
  return result;
}

template LagrangeToBezier<2> to_bezier<2>(const Lagrange<2>&);
template LagrangeToBezier<3> to_bezier<3>(const Lagrange<3>&);

}  // namespace castel
