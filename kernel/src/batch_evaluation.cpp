#include "castel/batch_evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif
#include <limits>
#include <string>

#include "castel/bspline_decomposition.hpp"
#include "castel/compensated_de_boor.hpp"
#include "castel/double_double.hpp"
#include "castel/error.hpp"

namespace castel {

namespace {

// Points per block: Horner's steps run over a block's points in the innermost loop, which
// the compiler turns into SIMD (2 doubles with SSE2, 4 with AVX when enabled).
constexpr std::size_t block = 8;

// The Taylor coefficients c_j = f^(j)(centre) R^j / j! of the piece's homogeneous
// coordinates, rounded once from double-double; M of them per power.
template <int D>
bool piece_coefficients(int p, std::span<const double> knots, std::span<const Vec<D>> poles,
                        std::span<const double> weights, double centre, DoubleDouble radius,
                        double* c) {
  const auto n = static_cast<std::size_t>(p) + 1;
  std::vector<DoubleDoubleVec<D>> h(n);
  std::vector<DoubleDoubleVec<2>> w;
  if (weights.empty()) {
    compensated_derivatives<D, DoubleDoubleVec<D>>(p, knots, poles, {}, centre, std::span(h));
  } else {
    // The homogeneous polynomial (w P, w): its first D coordinates, then w beside a 0.
    std::vector<Vec<D>> wp(n);
    std::vector<Vec<2>> ww(n);
    for (std::size_t i = 0; i < n; ++i) {
      wp[i] = weights[i] * poles[i];
      ww[i] = {{weights[i], 0.0}};
    }
    w.resize(n);
    compensated_derivatives<D, DoubleDoubleVec<D>>(p, knots, wp, {}, centre, std::span(h));
    compensated_derivatives<2, DoubleDoubleVec<2>>(p, knots, ww, {}, centre, std::span(w));
  }
  const int M = weights.empty() ? D : D + 1;
  DoubleDouble factor(1.0);  // R^j / j!
  bool finite = true;
  for (std::size_t j = 0; j < n; ++j) {
    if (j > 0) factor = factor * radius / DoubleDouble(static_cast<double>(j));
    for (int m = 0; m < M; ++m) {
      const DoubleDouble v = (m < D ? h[j][static_cast<std::size_t>(m)] : w[j][0]) * factor;
      c[j * static_cast<std::size_t>(M) + static_cast<std::size_t>(m)] = v.hi;
      finite = finite && std::isfinite(v.hi);
    }
  }
  return finite;
}

// Horner on B points of one piece: acc[m][l] = sum_j c_j x_l^j for each homogeneous
// coordinate m, then the point (divided by w when rational).
template <int D, int M, std::size_t B>
void horner_points(const double* c, int p, double centre, double inverse_radius, const double* t,
                   Vec<D>* out) {
  double x[B];
  for (std::size_t l = 0; l < B; ++l) x[l] = (t[l] - centre) * inverse_radius;
  double acc[M][B];
  const auto P = static_cast<std::size_t>(p);
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t l = 0; l < B; ++l) acc[m][l] = c[P * M + m];
  for (std::size_t j = P; j-- > 0;)
    for (std::size_t m = 0; m < M; ++m) {
      const double cj = c[j * M + m];
      for (std::size_t l = 0; l < B; ++l) acc[m][l] = acc[m][l] * x[l] + cj;
    }
  if constexpr (M == D) {
    for (std::size_t l = 0; l < B; ++l)
      for (std::size_t d = 0; d < D; ++d) out[l][d] = acc[d][l];
  } else {
    // One division a point: w's reciprocal, then D products (one rounding more than the
    // quotient), as rational_run_avx2 does for four points at once, where dividing each
    // coordinate made the divider the rational row's bottleneck.
    for (std::size_t l = 0; l < B; ++l) {
      const double inverse = 1 / acc[D][l];
      for (std::size_t d = 0; d < D; ++d) out[l][d] = acc[d][l] * inverse;
    }
  }
}

// The same on B points each in its own piece (random parameters): coefficient c[l], centre
// and inverse radius per point; the points' Horner chains are independent, so they overlap.
template <int D, int M, std::size_t B>
void horner_scattered(const double* const* c, int p, const double* centre, const double* inverse_radius,
                      const double* t, Vec<D>* out) {
  double x[B];
  for (std::size_t l = 0; l < B; ++l) x[l] = (t[l] - centre[l]) * inverse_radius[l];
  double acc[M][B];
  const auto P = static_cast<std::size_t>(p);
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t l = 0; l < B; ++l) acc[m][l] = c[l][P * M + m];
  for (std::size_t j = P; j-- > 0;)
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t l = 0; l < B; ++l) acc[m][l] = acc[m][l] * x[l] + c[l][j * M + m];
  for (std::size_t l = 0; l < B; ++l) {
    const double inverse = M == D ? 1.0 : 1 / acc[M - 1][l];  // as horner_points
    for (std::size_t d = 0; d < D; ++d) out[l][d] = M == D ? acc[d][l] : acc[d][l] * inverse;
  }
}

// t[i] <= t[i + 1] throughout: sorted and free of NaN (std::is_sorted passes NaNs), so
// that a run's end may be found by binary search. GCC 12 does not vectorise this loop
// (a double comparison into an integer mask), so with GCC or Clang it is written in their
// vector extension: two pairs per cmplepd, on any x86-64.
bool ascending(std::span<const double> t) {
  std::size_t i = 1;
  bool up = true;
#if defined(__GNUC__)
  typedef double pair __attribute__((vector_size(16)));
  typedef long long mask __attribute__((vector_size(16)));
  mask all = {-1, -1};
  // By 32, so that unsorted parameters are told within the first few.
  for (; i + 32 <= t.size() && (all[0] & all[1]) != 0; i += 32)
    for (std::size_t j = i; j < i + 32; j += 4) {
      pair a0, b0, a1, b1;
      std::memcpy(&a0, &t[j - 1], sizeof a0);
      std::memcpy(&b0, &t[j], sizeof b0);
      std::memcpy(&a1, &t[j + 1], sizeof a1);
      std::memcpy(&b1, &t[j + 2], sizeof b1);
      all &= (a0 <= b0) & (a1 <= b1);
    }
  up = (all[0] & all[1]) != 0;
  if (!up) return false;
#endif
  for (; i < t.size(); ++i) up &= t[i - 1] <= t[i];
  return up;
}

template <int D, int M>
void run_points(const double* c, int p, double centre, double inverse_radius, const double* t,
                std::size_t n, Vec<D>* out) {
  std::size_t i = 0;
  for (; i + block <= n; i += block) horner_points<D, M, block>(c, p, centre, inverse_radius, t + i, out + i);
  for (; i < n; ++i) horner_points<D, M, 1>(c, p, centre, inverse_radius, t + i, out + i);
}

// Horner with derivatives (the Taylor shift's first K + 1 rows) on B points:
// d[q][m][l] = g^(q)(x_l) / q! of the normalised piece g, then f^(q) = q! R^-q g^(q) and,
// when rational, the quotient rule (The NURBS Book eq. 4.8). d holds (K + 1) M B doubles.
template <int D, int M, std::size_t B>
void horner_derivatives(const double* c, int p, int K, int k, double centre, double inverse_radius,
                        const double* t, Vec<D>* out, double* d) {
  const auto P = static_cast<std::size_t>(p), KK = static_cast<std::size_t>(K);
  const auto at = [&](std::size_t q, std::size_t m) { return d + (q * M + m) * B; };
  double x[B];
  for (std::size_t l = 0; l < B; ++l) x[l] = (t[l] - centre) * inverse_radius;
  for (std::size_t i = 0; i < (KK + 1) * M * B; ++i) d[i] = 0;
  for (std::size_t m = 0; m < M; ++m)
    for (std::size_t l = 0; l < B; ++l) at(0, m)[l] = c[P * M + m];
  for (std::size_t j = P; j-- > 0;) {
    for (std::size_t q = std::min(KK, P - j); q >= 1; --q)
      for (std::size_t m = 0; m < M; ++m) {
        double* dq = at(q, m);
        const double* dp = at(q - 1, m);
        for (std::size_t l = 0; l < B; ++l) dq[l] = dq[l] * x[l] + dp[l];
      }
    for (std::size_t m = 0; m < M; ++m) {
      double* d0 = at(0, m);
      const double cj = c[j * M + m];
      for (std::size_t l = 0; l < B; ++l) d0[l] = d0[l] * x[l] + cj;
    }
  }
  double scale = 1;  // q! R^-q
  for (std::size_t q = 1; q <= KK; ++q) {
    scale *= static_cast<double>(q) * inverse_radius;
    for (std::size_t m = 0; m < M; ++m)
      for (std::size_t l = 0; l < B; ++l) at(q, m)[l] *= scale;
  }
  const auto stride = static_cast<std::size_t>(k) + 1;
  for (std::size_t l = 0; l < B; ++l) {
    Vec<D>* o = out + l * stride;
    if constexpr (M == D) {
      for (std::size_t q = 0; q <= KK; ++q)
        for (std::size_t e = 0; e < D; ++e) o[q][e] = at(q, e)[l];
      for (std::size_t q = KK + 1; q < stride; ++q) o[q] = Vec<D>{};
    } else {
      // Every order of a rational curve, from the homogeneous ones (0 above the degree).
      for (std::size_t q = 0; q < stride; ++q) {
        Vec<D> v;
        if (q <= KK)
          for (std::size_t e = 0; e < D; ++e) v[e] = at(q, e)[l];
        for (std::size_t i = 1; i <= std::min(q, KK); ++i)
          v -= (binomial(static_cast<int>(q), static_cast<int>(i)) * at(i, D)[l]) * o[q - i];
        o[q] = v / at(0, D)[l];
      }
    }
  }
}

// Derivatives 0..K for a fixed K = 0..3, specialised as D0 is: g_q = g^(q) / q! of the
// normalised piece by Horner on its own coefficients (derivative_coefficients_), one
// homogeneous coordinate at a time so that the K + 1 running sums stay in registers, every
// loop bound but the degree known at compile time; then f^(q) = q! R^-q g_q and, when
// rational, the quotient rule on the block.
template <int D, int M, int K, std::size_t B>
void horner_derivatives_fixed(const double* c, int p, std::size_t stride, double centre, double inverse_radius,
                              const double* t, Vec<D>* out) {
  const auto P = static_cast<std::size_t>(p);
  double x[B];
  for (std::size_t l = 0; l < B; ++l) x[l] = (t[l] - centre) * inverse_radius;
  double scales[K + 1];  // q! R^-q
  scales[0] = 1;
  for (int q = 1; q <= K; ++q) scales[q] = scales[q - 1] * (static_cast<double>(q) * inverse_radius);
  double d[K + 1][M][B];
  for (std::size_t m = 0; m < M; ++m) {
    // g_q by Horner on its own coefficients C(j + q, q) c_{j+q}, j = 0..P-q (after c in the
    // piece's block): P - q steps each, where shifting once with all rows took K P.
    double r[K + 1][B];
    const double* row = c;
    for (std::size_t q = 0; q <= static_cast<std::size_t>(K); row += (P - q + 1) * M, ++q) {
      const double top = row[(P - q) * M + m];
      for (std::size_t l = 0; l < B; ++l) r[q][l] = top;
      for (std::size_t j = P - q; j-- > 0;) {
        const double cj = row[j * M + m];
        for (std::size_t l = 0; l < B; ++l) r[q][l] = r[q][l] * x[l] + cj;
      }
    }
    // Polynomial: f^(q) = q! R^-q g_q now. Rational: the homogeneous g_q stay as they are.
    for (std::size_t l = 0; l < B; ++l) d[0][m][l] = r[0][l];
    for (int q = 1; q <= K; ++q)
      for (std::size_t l = 0; l < B; ++l) d[q][m][l] = M == D ? r[q][l] * scales[q] : r[q][l];
  }
  [[maybe_unused]] double inverse_w[B];
  if constexpr (M != D) {
    // The quotient rule on Taylor coefficients (Leibniz's rule divided by q!: no binomials):
    // f_q = (a_q - sum_{i=1..q} w_i f_{q-i}) / w_0, then f^(q) = q! R^-q f_q last.
#if defined(__GNUC__)
    if constexpr (B % 4 == 0) {
      // A block in GCC's vector extension, whole rows of lanes: written as loops over the
      // lanes, GCC 12 left it scalar, eight divisions a block (rational sorted D2, in cache:
      // 16.5 -> 11.5 ns a point).
      // Per lane the same IEEE operations in the same order as the single point below.
      typedef double lanes __attribute__((vector_size(B * sizeof(double))));
      lanes f[K + 1][M];  // (no function takes or returns these: that would change the ABI)
      std::memcpy(f, d, sizeof f);
      const lanes inverse = 1 / f[0][D];
      std::memcpy(inverse_w, &inverse, sizeof inverse);
      for (std::size_t q = 0; q <= static_cast<std::size_t>(K); ++q)
        for (std::size_t e = 0; e < D; ++e) {
          for (std::size_t i = 1; i <= q; ++i) f[q][e] -= f[i][D] * f[q - i][e];
          f[q][e] *= inverse;
        }
      std::memcpy(d, f, sizeof f);
    } else
#endif
    {
      for (std::size_t l = 0; l < B; ++l) inverse_w[l] = 1 / d[0][D][l];
      for (std::size_t q = 0; q <= static_cast<std::size_t>(K); ++q)
        for (std::size_t e = 0; e < D; ++e)
          for (std::size_t l = 0; l < B; ++l) {
            double v = d[q][e][l];
            for (std::size_t i = 1; i <= q; ++i) v -= d[i][D][l] * d[q - i][e][l];
            d[q][e][l] = v * inverse_w[l];
          }
    }
    // Orders above the degree: not 0 for a rational curve; f_q = -sum_{i=1..K} w_i f_{q-i}
    // / w_0 (the last K kept in f, by q mod 4).
    if (stride > K + 1)
      for (std::size_t l = 0; l < B; ++l) {
        Vec<D> f[4];
        for (int q = 0; q <= K; ++q)
          for (std::size_t e = 0; e < D; ++e) f[q][e] = d[q][e][l];
        double scale = scales[K];
        for (std::size_t q = K + 1; q < stride; ++q) {
          Vec<D> v;
          for (std::size_t i = 1; i <= K; ++i)
            for (std::size_t e = 0; e < D; ++e) v[e] -= d[i][D][l] * f[(q - i) % 4][e];
          f[q % 4] = v * inverse_w[l];
          scale *= static_cast<double>(q) * inverse_radius;
          out[l * stride + q] = f[q % 4] * scale;
        }
      }
    for (int q = 1; q <= K; ++q)
      for (std::size_t e = 0; e < D; ++e)
        for (std::size_t l = 0; l < B; ++l) d[q][e][l] *= scales[q];
  }
  for (std::size_t l = 0; l < B; ++l) {
    Vec<D>* o = out + l * stride;
#if defined(__GNUC__)
    // The point's (K + 1) D doubles, two a store: GCC leaves this transpose scalar, and at
    // one store a cycle it was half of the cubic D2's time.
    static_assert(sizeof(Vec<D>) == D * sizeof(double));
    typedef double pair __attribute__((vector_size(16)));
    constexpr std::size_t W = (K + 1) * D;
    auto* bytes = reinterpret_cast<unsigned char*>(o);
    std::size_t a = 0;
    for (; a + 2 <= W; a += 2) {
      const pair v = {d[a / D][a % D][l], d[(a + 1) / D][(a + 1) % D][l]};
      std::memcpy(bytes + a * sizeof(double), &v, sizeof v);
    }
    if (a < W) o[a / D][a % D] = d[a / D][a % D][l];
#else
    for (int q = 0; q <= K; ++q)
      for (std::size_t e = 0; e < D; ++e) o[q][e] = d[q][e][l];
#endif
    if constexpr (M == D)
      for (std::size_t q = K + 1; q < stride; ++q) o[q] = Vec<D>{};
  }
}

template <int D, int M, int K>
void run_derivatives_fixed(const double* c, int p, std::size_t stride, double centre, double inverse_radius,
                           const double* t, std::size_t n, Vec<D>* out) {
  std::size_t i = 0;
  for (; i + block <= n; i += block)
    horner_derivatives_fixed<D, M, K, block>(c, p, stride, centre, inverse_radius, t + i, out + i * stride);
  for (; i < n; ++i) horner_derivatives_fixed<D, M, K, 1>(c, p, stride, centre, inverse_radius, t + i, out + i * stride);
}

// Runtime dispatch: the kernels compiled a second time for AVX2 and FMA (4 doubles per
// instruction, Horner's step acc x + c rounded once) where the CPU has them; the default
// build needs only SSE2. The error bounds of the header hold on both (Higham's Thm 5.1
// counts two roundings a step, FMA makes one); the tests measure both. Within a build,
// sorted runs, scattered blocks and single points must stay identical:
// - D0 (sorted runs, scattered blocks, single points all in the AVX2 build): written
//   acc * x + c and contracted by the compiler, its one product feeding one sum in every
//   variant (the tests check the identity); explicit std::fma here stopped GCC 12 from
//   vectorising the sorted run well (1.8 -> 4.5 ns).
// - Derivatives: AVX2 without FMA, so nothing is contracted (contraction left to the
//   compiler differed between blocks of 8 and single points) and the results are SSE2's
//   bit for bit. Explicit std::fma is no way out: GCC 12 leaves the blocks' fixed-length
//   lane loops of std::fma scalar (its SLP vectoriser takes a * b + c, not the call), which
//   made the rational kernel, the one that used it, scalar: sorted D2 13.8 ns.
// Measured here (EPYC, in cache): sorted D0 cubic 2.6 -> 1.8 ns, degree 7 3.8 -> 2.4,
// rational 5.1 -> 2.9 (4-wide division); sorted D2 cubic 6.8 -> 5.1, rational 17.6 -> 13.8
// (and to about 11 with the quotient rule in lanes, below). Then (2048 sorted points, same
// run): the rational D0 run in registers, rational_run_avx2, 2.0 -> 1.3 ns (cubic 1.25);
// derivatives_avx2, sorted D2 cubic 5.9 -> 4.4, rational 10.1 -> 6.2.
#if defined(__GNUC__) && defined(__x86_64__)
#define CASTEL_BATCH_AVX2 1
// Four points' W values (one register each, value k of point l in lane l of v[k]) stored as
// the points' W consecutive doubles: the points of a 2D or 3D run by one register transpose,
// wider ones by 4 x 4 transposes, then pairs, then single values.
template <std::size_t W>
__attribute__((target("avx2"), always_inline)) inline void store_lanes(const __m256d* v, double* o) {
  if constexpr (W == 2) {
    const __m256d lo = _mm256_unpacklo_pd(v[0], v[1]), hi = _mm256_unpackhi_pd(v[0], v[1]);  // x0 y0 x2 y2, x1 y1 x3 y3
    _mm256_storeu_pd(o, _mm256_permute2f128_pd(lo, hi, 0x20));
    _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(lo, hi, 0x31));
  } else if constexpr (W == 3) {
    const __m256d xy = _mm256_unpacklo_pd(v[0], v[1]);     // x0 y0 x2 y2
    const __m256d zx = _mm256_shuffle_pd(v[2], v[0], 0xA);  // z0 x1 z2 x3
    const __m256d yz = _mm256_unpackhi_pd(v[1], v[2]);     // y1 z1 y3 z3
    _mm256_storeu_pd(o, _mm256_permute2f128_pd(xy, zx, 0x20));
    _mm256_storeu_pd(o + 4, _mm256_permute2f128_pd(yz, xy, 0x30));
    _mm256_storeu_pd(o + 8, _mm256_permute2f128_pd(zx, yz, 0x31));
  } else {
    std::size_t k = 0;
    for (; k + 4 <= W; k += 4) {
      const __m256d t0 = _mm256_unpacklo_pd(v[k], v[k + 1]), t1 = _mm256_unpackhi_pd(v[k], v[k + 1]);
      const __m256d t2 = _mm256_unpacklo_pd(v[k + 2], v[k + 3]), t3 = _mm256_unpackhi_pd(v[k + 2], v[k + 3]);
      _mm256_storeu_pd(o + k, _mm256_permute2f128_pd(t0, t2, 0x20));
      _mm256_storeu_pd(o + W + k, _mm256_permute2f128_pd(t1, t3, 0x20));
      _mm256_storeu_pd(o + 2 * W + k, _mm256_permute2f128_pd(t0, t2, 0x31));
      _mm256_storeu_pd(o + 3 * W + k, _mm256_permute2f128_pd(t1, t3, 0x31));
    }
    if (k + 2 <= W) {
      const __m256d lo = _mm256_unpacklo_pd(v[k], v[k + 1]), hi = _mm256_unpackhi_pd(v[k], v[k + 1]);
      _mm_storeu_pd(o + k, _mm256_castpd256_pd128(lo));
      _mm_storeu_pd(o + W + k, _mm256_castpd256_pd128(hi));
      _mm_storeu_pd(o + 2 * W + k, _mm256_extractf128_pd(lo, 1));
      _mm_storeu_pd(o + 3 * W + k, _mm256_extractf128_pd(hi, 1));
      k += 2;
    }
    if (k < W) {
      const __m128d lo = _mm256_castpd256_pd128(v[k]), hi = _mm256_extractf128_pd(v[k], 1);
      _mm_storel_pd(o + k, lo);
      _mm_storeh_pd(o + W + k, lo);
      _mm_storel_pd(o + 2 * W + k, hi);
      _mm_storeh_pd(o + 3 * W + k, hi);
    }
  }
}
// A rational sorted run in blocks of 8 points, coordinates side by side: four Horner chains
// per 4 points (GCC's own vectorisation of horner_points works in the points' layout, where
// w is repeated beside each coordinate: 1.5 times the products and a division per
// coordinate), one division per 4 points, and a transpose to the points. Per lane the
// operations of horner_points in this build (acc x + c, then x (1 / w)), so that blocks, the
// tail and single points agree bit for bit.
template <int D>
__attribute__((target("avx2,fma"), flatten)) void rational_run_avx2(const double* c, int p, double centre,
                                                                 double inverse_radius, const double* t,
                                                                 std::size_t n, Vec<D>* out) {
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  constexpr std::size_t M = D + 1;
  const auto P = static_cast<std::size_t>(p);
  const __m256d centre4 = _mm256_set1_pd(centre), inverse_radius4 = _mm256_set1_pd(inverse_radius);
  const __m256d one = _mm256_set1_pd(1.0);
  std::size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    __m256d x[2], acc[M][2];
    for (std::size_t h = 0; h < 2; ++h)
      x[h] = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(t + i + 4 * h), centre4), inverse_radius4);
    for (std::size_t m = 0; m < M; ++m) acc[m][0] = acc[m][1] = _mm256_broadcast_sd(c + P * M + m);
    for (std::size_t j = P; j-- > 0;)
      for (std::size_t m = 0; m < M; ++m) {
        const __m256d cj = _mm256_broadcast_sd(c + j * M + m);
        // Written acc x + c, as in horner_points, and contracted (or not) alike: the Release
        // build fuses both, the sanitizer build (-O1) neither.
        for (std::size_t h = 0; h < 2; ++h) acc[m][h] = _mm256_add_pd(_mm256_mul_pd(acc[m][h], x[h]), cj);
      }
    for (std::size_t h = 0; h < 2; ++h) {
      const __m256d inverse = _mm256_div_pd(one, acc[D][h]);
      __m256d v[D];
      for (std::size_t d = 0; d < D; ++d) v[d] = _mm256_mul_pd(acc[d][h], inverse);
      store_lanes<D>(v, &out[i + 4 * h][0]);
    }
  }
  for (; i < n; ++i) horner_points<D, M, 1>(c, p, centre, inverse_radius, t + i, out + i);
}
template <int D, int M>
__attribute__((target("avx2,fma"), flatten)) void run_points_avx2(const double* c, int p, double centre,
                                                               double inverse_radius, const double* t,
                                                               std::size_t n, Vec<D>* out) {
  if constexpr (M != D) return rational_run_avx2<D>(c, p, centre, inverse_radius, t, n, out);
  run_points<D, M>(c, p, centre, inverse_radius, t, n, out);
}
template <int D, int M>
__attribute__((target("avx2,fma"), flatten)) void horner_scattered_avx2(const double* const* c, int p,
                                                                         const double* centre,
                                                                         const double* inverse_radius,
                                                                         const double* t, Vec<D>* out) {
  horner_scattered<D, M, block>(c, p, centre, inverse_radius, t, out);
}
// Random parameters on a curve of at most 4 pieces (a Bézier curve up to degree 12): blocks
// of 4 points, each lane's coefficients taken from the pieces' values side by side
// (lanes_ table, 4 doubles per coefficient) by one cross-lane permute (vpermps), not
// gathered point by point nor sorted by piece. Per lane the operations of horner_points,
// the product-sum written as there (contracted alike), so the results are the single
// point's bit for bit. N is the piece count. Returns how many points it evaluated: it stops
// at a block with a point outside the domain (or NaN), and before the last 1 to 3 points.
__attribute__((target("avx2,fma"), always_inline)) inline __m256d lane_values(const double* values, __m256i index) {
  return _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(_mm256_loadu_pd(values)), index));
}
template <int D, int M, int N>
__attribute__((target("avx2,fma"))) std::size_t horner_lanes_avx2(const double* lanes, int p, const double* breaks,
                                                                  bool right, const double* t, std::size_t n,
                                                                  Vec<D>* out) {
  typedef double v4 __attribute__((vector_size(32)));
  typedef long long i4 __attribute__((vector_size(32)));
  const auto P = static_cast<std::size_t>(p);
  const v4 first = _mm256_set1_pd(breaks[0]), last = _mm256_set1_pd(breaks[N]);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const v4 tv = _mm256_loadu_pd(t + i);
    if (_mm256_movemask_pd((v4)((tv >= first) & (tv <= last))) != 0xF) break;  // outside, or NaN
    i4 piece = {0, 0, 0, 0};  // how many inner breaks are at or before t (Side::right), before it (left)
    for (int k = 1; k < N; ++k) {
      const v4 at = _mm256_set1_pd(breaks[k]);
      piece -= right ? (i4)(tv >= at) : (i4)(tv > at);
    }
    // The permute's 32-bit indices: 2k and 2k + 1 for a lane in piece k.
    const i4 odd = {1LL << 32, 1LL << 32, 1LL << 32, 1LL << 32};
    const __m256i index = (__m256i)((piece << 1) | (piece << 33) | odd);
    // The lane's centre and inverse radius, then its coefficients.
    const v4 x = (tv - lane_values(lanes, index)) * lane_values(lanes + 4, index);
    const double* c = lanes + 8;
    v4 acc[M];
    for (std::size_t m = 0; m < M; ++m) acc[m] = lane_values(c + (P * M + m) * 4, index);
    for (std::size_t j = P; j-- > 0;)
      for (std::size_t m = 0; m < M; ++m) acc[m] = acc[m] * x + lane_values(c + (j * M + m) * 4, index);
    if constexpr (M != D) {
      const v4 inverse = 1 / acc[D];  // as horner_points
      for (std::size_t d = 0; d < D; ++d) acc[d] *= inverse;
    }
    for (std::size_t l = 0; l < 4; ++l)
      for (std::size_t d = 0; d < D; ++d) out[i + l][d] = acc[d][l];
  }
  return i;
}
template <int D, int M>
std::size_t horner_lanes_dispatched(const double* lanes, int pieces, int p, const double* breaks, bool right,
                                    const double* t, std::size_t n, Vec<D>* out) {
  switch (pieces) {
    case 1: return horner_lanes_avx2<D, M, 1>(lanes, p, breaks, right, t, n, out);
    case 2: return horner_lanes_avx2<D, M, 2>(lanes, p, breaks, right, t, n, out);
    case 3: return horner_lanes_avx2<D, M, 3>(lanes, p, breaks, right, t, n, out);
    default: return horner_lanes_avx2<D, M, 4>(lanes, p, breaks, right, t, n, out);
  }
}
// Derivatives 0..K (no order above them asked) on blocks of 4 points: all (K + 1) M Horner
// rows in registers, for a rational curve the quotient rule there, and a transpose to the
// points (GCC 12 kept the rows of horner_derivatives_fixed on the stack and stored the
// points two doubles at a time: sorted D2, in cache, rational 9.9 -> 6.3 ns a point). Per
// lane the operations of horner_derivatives_fixed, unfused (AVX2 without FMA), in the same
// order: the SSE2 results bit for bit.
template <int D, int M, int K>
__attribute__((target("avx2"), flatten)) void derivatives_avx2(const double* c, int p, double centre,
                                                            double inverse_radius, const double* t, std::size_t n,
                                                            Vec<D>* out) {
  static_assert(sizeof(Vec<D>) == D * sizeof(double));
  constexpr std::size_t W = (K + 1) * D;
  const auto P = static_cast<std::size_t>(p);
  double scales[K + 1];  // q! R^-q, as horner_derivatives_fixed
  scales[0] = 1;
  for (int q = 1; q <= K; ++q) scales[q] = scales[q - 1] * (static_cast<double>(q) * inverse_radius);
  const __m256d centre4 = _mm256_set1_pd(centre), inverse_radius4 = _mm256_set1_pd(inverse_radius);
  std::size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d x = _mm256_mul_pd(_mm256_sub_pd(_mm256_loadu_pd(t + i), centre4), inverse_radius4);
    __m256d r[K + 1][M];
    const double* row = c;
    for (std::size_t q = 0; q <= static_cast<std::size_t>(K); row += (P - q + 1) * M, ++q) {
      for (std::size_t m = 0; m < M; ++m) r[q][m] = _mm256_broadcast_sd(row + (P - q) * M + m);
      for (std::size_t j = P - q; j-- > 0;)
        for (std::size_t m = 0; m < M; ++m)
          r[q][m] = _mm256_add_pd(_mm256_mul_pd(r[q][m], x), _mm256_broadcast_sd(row + j * M + m));
    }
    [[maybe_unused]] __m256d inverse;
    if constexpr (M != D) inverse = _mm256_div_pd(_mm256_set1_pd(1.0), r[0][D]);
    __m256d v[W];
    for (std::size_t q = 0; q <= static_cast<std::size_t>(K); ++q)
      for (std::size_t e = 0; e < static_cast<std::size_t>(D); ++e) {
        if constexpr (M != D) {
          __m256d f = r[q][e];
          for (std::size_t k = 1; k <= q; ++k) f = _mm256_sub_pd(f, _mm256_mul_pd(r[k][D], r[q - k][e]));
          r[q][e] = _mm256_mul_pd(f, inverse);
        }
        v[q * D + e] = q == 0 ? r[q][e] : _mm256_mul_pd(r[q][e], _mm256_set1_pd(scales[q]));
      }
    store_lanes<W>(v, &out[i * (K + 1)][0]);
  }
  for (; i < n; ++i)
    horner_derivatives_fixed<D, M, K, 1>(c, p, K + 1, centre, inverse_radius, t + i, out + i * (K + 1));
}
// Derivatives: AVX2 without FMA, nothing to contract: the SSE2 results exactly.
template <int D, int M, int K>
__attribute__((target("avx2"), flatten)) void run_derivatives_fixed_avx2(const double* c, int p, std::size_t stride,
                                                                        double centre, double inverse_radius,
                                                                        const double* t, std::size_t n, Vec<D>* out) {
  if constexpr (K > 0)
    if (stride == K + 1) return derivatives_avx2<D, M, K>(c, p, centre, inverse_radius, t, n, out);
  run_derivatives_fixed<D, M, K>(c, p, stride, centre, inverse_radius, t, n, out);
}
#endif

bool cpu_has_avx2() {
#ifdef CASTEL_BATCH_AVX2
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

bool& avx2_on() {
  static bool on = cpu_has_avx2();
  return on;
}

template <int D, int M>
void run_points_dispatched(const double* c, int p, double centre, double inverse_radius, const double* t,
                           std::size_t n, Vec<D>* out) {
#ifdef CASTEL_BATCH_AVX2
  if (avx2_on()) return run_points_avx2<D, M>(c, p, centre, inverse_radius, t, n, out);
#endif
  run_points<D, M>(c, p, centre, inverse_radius, t, n, out);
}

template <int D, int M>
void horner_scattered_dispatched(const double* const* c, int p, const double* centre, const double* inverse_radius,
                                 const double* t, Vec<D>* out) {
#ifdef CASTEL_BATCH_AVX2
  if (avx2_on()) return horner_scattered_avx2<D, M>(c, p, centre, inverse_radius, t, out);
#endif
  horner_scattered<D, M, block>(c, p, centre, inverse_radius, t, out);
}

template <int D, int M, int K>
void run_derivatives_dispatched(const double* c, int p, std::size_t stride, double centre, double inverse_radius,
                                const double* t, std::size_t n, Vec<D>* out) {
#ifdef CASTEL_BATCH_AVX2
  if (avx2_on()) return run_derivatives_fixed_avx2<D, M, K>(c, p, stride, centre, inverse_radius, t, n, out);
#endif
  run_derivatives_fixed<D, M, K>(c, p, stride, centre, inverse_radius, t, n, out);
}

template <int D, int M>
void run_derivatives(const double* c, int p, int k, double centre, double inverse_radius, const double* t,
                     std::size_t n, Vec<D>* out) {
  const int K = std::min(k, p);
  const auto stride = static_cast<std::size_t>(k) + 1;
  switch (K) {
    case 0: return run_derivatives_dispatched<D, M, 0>(c, p, stride, centre, inverse_radius, t, n, out);
    case 1: return run_derivatives_dispatched<D, M, 1>(c, p, stride, centre, inverse_radius, t, n, out);
    case 2: return run_derivatives_dispatched<D, M, 2>(c, p, stride, centre, inverse_radius, t, n, out);
    case 3: return run_derivatives_dispatched<D, M, 3>(c, p, stride, centre, inverse_radius, t, n, out);
    default: break;
  }
  std::vector<double> d((static_cast<std::size_t>(K) + 1) * M);
  for (std::size_t i = 0; i < n; ++i)
    horner_derivatives<D, M, 1>(c, p, K, k, centre, inverse_radius, t + i, out + i * stride, d.data());
}

}  // namespace

template <int D>
BSplineEvaluator<D>::BSplineEvaluator(const BSpline<D>& curve)
    : curve_(curve),
      degree_(curve.degree()),
      rational_(curve.is_rational()),
      homogeneous_(curve.is_rational() ? D + 1 : D),
      first_(curve.domain().first),
      last_(curve.domain().last) {
  const int p = degree_, n = curve.pole_count();
  const auto& u = curve.knots();
  const int m = (p + 2) / 3;  // pieces per span: ceil(p / 3)
  const std::size_t per_piece = (static_cast<std::size_t>(p) + 1) * static_cast<std::size_t>(homogeneous_);
  breaks_.push_back(first_);
  for (int i = p; i < n; ++i) {
    const double lo = u[static_cast<std::size_t>(i)], hi = u[static_cast<std::size_t>(i) + 1];
    if (!(lo < hi)) continue;
    // m equal pieces, or one where the span is too short for its inner breaks to differ.
    std::vector<double> cuts{lo};
    for (int s = 1; s < m; ++s) cuts.push_back(lo + (hi - lo) * (static_cast<double>(s) / m));
    cuts.push_back(hi);
    if (!std::is_sorted(cuts.begin(), cuts.end(), std::less_equal<>{})) cuts = {lo, hi};
    const auto piece = curve.span_piece(i);
    for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
      const double a = cuts[s], b = cuts[s + 1];
      const double centre = a + (b - a) / 2;
      const double inverse_radius = 2 / (b - a);
      coefficients_.resize(coefficients_.size() + per_piece);
      double* c = coefficients_.data() + coefficients_.size() - per_piece;
      // x = (t - centre) / radius exactly as evaluation rounds it: R = 1 / inverse_radius.
      if (!piece_coefficients<D>(p, piece.knots, piece.poles, piece.weights, centre,
                                 DoubleDouble(1.0) / inverse_radius, c)) {
        // Derivatives beyond the doubles (very short spans of high degree): the same
        // polynomial with its knots mapped to x first, R = 1.
        std::vector<double> mapped(piece.knots.begin(), piece.knots.end());
        for (double& k : mapped) k = (k - centre) * inverse_radius;
        piece_coefficients<D>(p, mapped, piece.poles, piece.weights, 0.0, DoubleDouble(1.0), c);
      }
      centres_.push_back(centre);
      inverse_radii_.push_back(inverse_radius);
      breaks_.push_back(b);
    }
  }
  // Per piece: its coefficients, then for q = 1..min(3, p) those of g_q, C(j + q, q) c_{j+q}
  // (integers times c: one rounding each), for the derivative kernels. Higher orders (k > 3)
  // use the first part only.
  {
    const auto P = static_cast<std::size_t>(p), M = static_cast<std::size_t>(homogeneous_);
    const std::size_t Q = std::min<std::size_t>(3, P);
    for (std::size_t k = 0; k + 1 < breaks_.size(); ++k) {
      const double* c = coefficients_.data() + k * per_piece;
      derivative_coefficients_.insert(derivative_coefficients_.end(), c, c + per_piece);
      for (std::size_t q = 1; q <= Q; ++q)
        for (std::size_t j = 0; j + q <= P; ++j)
          for (std::size_t e = 0; e < M; ++e)
            derivative_coefficients_.push_back(binomial(static_cast<int>(j + q), static_cast<int>(q)) * c[(j + q) * M + e]);
    }
  }
#ifdef CASTEL_BATCH_AVX2
  // Curves of at most 4 pieces: the pieces' values side by side, for random parameters
  // (horner_lanes_avx2; no other build reads them).
  if (piece_count() <= 4) {
    const auto P = static_cast<std::size_t>(p), M = static_cast<std::size_t>(homogeneous_);
    const auto last = static_cast<std::size_t>(piece_count()) - 1;
    const auto side_by_side = [&](auto value) {
      for (std::size_t k = 0; k < 4; ++k) lanes_.push_back(value(std::min(k, last)));
    };
    side_by_side([&](std::size_t k) { return centres_[k]; });
    side_by_side([&](std::size_t k) { return inverse_radii_[k]; });
    for (std::size_t i = 0; i < (P + 1) * M; ++i)
      side_by_side([&](std::size_t k) { return coefficients_[k * per_piece + i]; });
  }
#endif
  const int count = piece_count();
  const auto buckets = static_cast<std::size_t>(2 * count);
  bucket_scale_ = static_cast<double>(buckets) / (last_ - first_);
  bucket_first_.resize(buckets + 1);
  for (std::size_t q = 0; q <= buckets; ++q) {
    const double edge = first_ + static_cast<double>(q) / bucket_scale_;
    const auto it = std::upper_bound(breaks_.begin() + 1, breaks_.end() - 1, edge);
    bucket_first_[q] = static_cast<int>(it - (breaks_.begin() + 1));
  }
  // The branchless walk of locate_scattered: from a piece at or before t's, walk_steps_
  // steps of k += (t past walk_[k]), walk_ the breaks after each piece then +inf.
  walk_start_.resize(buckets);
  int steps = 1;
  for (std::size_t q = 0; q < buckets; ++q) {
    walk_start_[q] = std::max(0, bucket_first_[q] - 1);
    steps = std::max(steps, bucket_first_[q + 1] + 2 - walk_start_[q]);
  }
  walk_steps_ = std::min(steps, 16);  // beyond, locate's binary search takes over
  walk_.assign(static_cast<std::size_t>(count + walk_steps_), std::numeric_limits<double>::infinity());
  for (int k = 0; k + 1 < count; ++k) walk_[static_cast<std::size_t>(k)] = breaks_[static_cast<std::size_t>(k) + 1];
  walk_lower_.assign(breaks_.begin(), breaks_.end() - 1);
  walk_lower_[0] = -std::numeric_limits<double>::infinity();
}

template <int D>
void BSplineEvaluator<D>::locate_scattered(const double* t, Side side, int* piece) const {
  const int last = piece_count() - 1;
  const int buckets = static_cast<int>(walk_start_.size());
  int k[block];
  for (std::size_t l = 0; l < block; ++l)
    k[l] = walk_start_[static_cast<std::size_t>(std::clamp(static_cast<int>((t[l] - first_) * bucket_scale_), 0, buckets - 1))];
  // The block's walks step by step side by side: 8 independent chains of dependent loads
  // overlap, where one point after another waited for each chain.
  const auto at = [&](int i) { return walk_[static_cast<std::size_t>(i)]; };
  if (side == Side::right)
    for (int s = 0; s < walk_steps_; ++s)
      for (std::size_t l = 0; l < block; ++l) k[l] += t[l] >= at(k[l]);
  else
    for (int s = 0; s < walk_steps_; ++s)
      for (std::size_t l = 0; l < block; ++l) k[l] += t[l] > at(k[l]);
  for (std::size_t l = 0; l < block; ++l) {
    // Branchless too: with few pieces, k == 0 and k == last are each a coin toss, and their
    // branches were mispredicted (the degree-7 Bézier's 3 pieces ran 2.4x slower than a spline's).
    const auto K = static_cast<std::size_t>(std::min(k[l], last));
    const bool found = side == Side::right ? (t[l] >= walk_lower_[K]) & (t[l] < walk_[K])
                                           : (t[l] > walk_lower_[K]) & (t[l] <= walk_[K]);
    piece[l] = found ? static_cast<int>(K) : locate(t[l], side);
  }
}

template <int D>
BSplineEvaluator<D>::BSplineEvaluator(const Bezier<D>& curve) : BSplineEvaluator(to_bspline(curve)) {}

// The piece of t in [first, last]: Side::right the last with breaks[k] <= t, Side::left the
// first with t <= breaks[k + 1]; the bucket of t (widened by one each way against rounding)
// bounds a binary search, and a walk fixes what rounding may still have moved.
template <int D>
int BSplineEvaluator<D>::locate(double t, Side side) const {
  const int last = piece_count() - 1;
  const int buckets = static_cast<int>(bucket_first_.size()) - 1;
  const int q = std::clamp(static_cast<int>((t - first_) * bucket_scale_), 0, buckets - 1);
  const int lo = bucket_first_[static_cast<std::size_t>(std::max(q - 1, 0))];
  const int hi = bucket_first_[static_cast<std::size_t>(std::min(q + 2, buckets))];
  const auto begin = breaks_.begin() + lo + 1, end = breaks_.begin() + hi + 1;
  int k = lo + static_cast<int>((side == Side::right ? std::upper_bound(begin, end, t) : std::lower_bound(begin, end, t)) - begin);
  k = std::min(k, last);
  const auto at = [&](int i) { return breaks_[static_cast<std::size_t>(i)]; };
  if (side == Side::right) {
    while (k > 0 && t < at(k)) --k;
    while (k < last && t >= at(k + 1)) ++k;
  } else {
    while (k > 0 && t <= at(k)) --k;
    while (k < last && t > at(k + 1)) ++k;
  }
  return k;
}

template <int D>
int BSplineEvaluator<D>::locate_from(double t, int hint, Side side) const {
  const int last = piece_count() - 1;
  const auto at = [&](int i) { return breaks_[static_cast<std::size_t>(i)]; };
  // A sorted run: t is in the hint's piece or one of the next two.
  for (int k = hint; k <= std::min(hint + 2, last); ++k) {
    const bool in = side == Side::right ? (t >= at(k) || k == 0) && (t < at(k + 1) || k == last)
                                        : (t > at(k) || k == 0) && (t <= at(k + 1) || k == last);
    if (in) return k;
  }
  return locate(t, side);
}

template <int D>
template <class Kernel>
void BSplineEvaluator<D>::for_each_run(std::span<const double> t, bool sorted, std::size_t stride,
                                       std::span<Vec<D>> out, Extrapolation policy, Side side, int k,
                                       Kernel&& kernel) const {
  const std::size_t n = t.size();
  const int last = piece_count() - 1;
  int piece = 0;
  for (std::size_t i = 0; i < n;) {
    const double ti = t[i];
    if (!(ti >= first_ && ti <= last_)) {
      const double v = curve_.parameter(ti, policy);  // BSpline::evaluate's errors
      if (v >= first_ && v <= last_) {
        kernel(locate(v, side), &v, 1, &out[i * stride]);
      } else if (k == 0) {  // extended: the power form is only accurate on its piece
        out[i] = curve_.evaluate(v, Extrapolation::extend, side);
      } else {
        const auto d = curve_.derivatives(v, k, Extrapolation::extend, side);
        std::copy(d.begin(), d.end(), out.begin() + static_cast<std::ptrdiff_t>(i * stride));
      }
      ++i;
      continue;
    }
    piece = locate_from(ti, piece, side);
    // The run of the next parameters in the same piece (and in the domain): in a sorted
    // span (no NaN), those before the first past the piece's end, by binary search.
    const auto P = static_cast<std::size_t>(piece);
    std::size_t j = i + 1;
    const auto next = t.begin() + static_cast<std::ptrdiff_t>(j);
    if (side == Side::right) {
      const double lo = breaks_[P];
      const double hi = piece == last ? std::nextafter(last_, std::numeric_limits<double>::infinity()) : breaks_[P + 1];
      if (sorted)
        j = static_cast<std::size_t>(std::lower_bound(next, t.end(), hi) - t.begin());
      else
        while (j < n && t[j] >= lo && t[j] < hi) ++j;
    } else {
      const double lo = piece == 0 ? std::nextafter(first_, -std::numeric_limits<double>::infinity()) : breaks_[P];
      const double hi = breaks_[P + 1];
      if (sorted)
        j = static_cast<std::size_t>(std::upper_bound(next, t.end(), hi) - t.begin());
      else
        while (j < n && t[j] > lo && t[j] <= hi) ++j;
    }
    kernel(piece, &t[i], j - i, &out[i * stride]);
    i = j;
  }
}

template <int D>
bool BSplineEvaluator<D>::within(std::span<const double> t) const {
  std::size_t i = 0;
  bool inside = true;
#if defined(__GNUC__)
  // Two at a time in GCC's vector extension, as in ascending(): GCC 12 leaves the plain loop
  // scalar, 10 instructions a point on a Bézier curve at random parameters.
  typedef double pair __attribute__((vector_size(16)));
  typedef long long mask __attribute__((vector_size(16)));
  mask all = {-1, -1};
  const pair lo = {first_, first_}, hi = {last_, last_};
  for (; i + 2 <= t.size(); i += 2) {
    pair x;
    std::memcpy(&x, &t[i], sizeof x);
    all &= (x >= lo) & (x <= hi);  // false for NaN
  }
  inside = (all[0] & all[1]) != 0;
#endif
  for (; i < t.size(); ++i) inside &= (t[i] >= first_) & (t[i] <= last_);
  return inside;
}

// A chunk of 256 parameters of a curve of few pieces (a Bézier curve: ceil(p / 3) of
// them), all in the domain: its points grouped by piece (a counting sort of their indices),
// each group evaluated as a sorted run is, and the results put back in place.
// Per point the same operations as the scattered blocks, so the results are the same; the
// coefficients are read once per group, not gathered point by point.
template <int D>
template <class Kernel>
void BSplineEvaluator<D>::grouped(std::span<const double> t, std::span<Vec<D>> out, Vec<D>* og, Side side,
                                  Kernel&& kernel) const {
  constexpr std::size_t chunk = 256;
  // The piece of t: how many inner breaks are at or before it (Side::right; before it,
  // Side::left): exact, a few comparisons each, no search.
  int piece[chunk] = {};
  for (std::size_t b = 1; b + 1 < breaks_.size(); ++b) {
    const double at = breaks_[b];
    if (side == Side::right)
      for (std::size_t i = 0; i < chunk; ++i) piece[i] += t[i] >= at;
    else
      for (std::size_t i = 0; i < chunk; ++i) piece[i] += t[i] > at;
  }
  // A counting sort with four interleaved counters a piece (point i uses set i mod 4): with
  // one set, each count waits on the store of the one before when neighbours share a
  // piece, a store-to-load chain of about 5 cycles a point, most of a Bézier's time here.
  constexpr std::size_t sets = 4;
  static_assert(chunk % sets == 0);
  std::size_t count[sets][few_pieces] = {};
  for (std::size_t i = 0; i < chunk; i += sets)
    for (std::size_t q = 0; q < sets; ++q) ++count[q][static_cast<std::size_t>(piece[i + q])];
  std::size_t start[few_pieces + 1], next[sets][few_pieces], order[chunk];
  std::size_t placed = 0;
  for (std::size_t k = 0; k < few_pieces; ++k) {
    start[k] = placed;
    for (std::size_t q = 0; q < sets; ++q) {
      next[q][k] = placed;
      placed += count[q][k];
    }
  }
  start[few_pieces] = placed;
  for (std::size_t i = 0; i < chunk; i += sets)
    for (std::size_t q = 0; q < sets; ++q) order[next[q][static_cast<std::size_t>(piece[i + q])]++] = i + q;
  double tg[chunk];
  for (std::size_t j = 0; j < chunk; ++j) tg[j] = t[order[j]];
  for (std::size_t k = 0; k < static_cast<std::size_t>(piece_count()); ++k)
    if (start[k + 1] > start[k]) kernel(k, tg + start[k], start[k + 1] - start[k], og + start[k]);
  for (std::size_t j = 0; j < chunk; ++j) out[order[j]] = og[j];
}

template <int D>
void BSplineEvaluator<D>::evaluate(std::span<const double> t, std::span<Vec<D>> out, Extrapolation policy,
                                   Side side) const {
  if (out.size() != t.size())
    throw Error("out: " + std::to_string(t.size()) + " points are needed (one per parameter), got " +
                std::to_string(out.size()));
  const auto per_piece = (static_cast<std::size_t>(degree_) + 1) * static_cast<std::size_t>(homogeneous_);
  const auto runs = [&](std::span<const double> ts, bool sorted, std::span<Vec<D>> os) {
    for_each_run(ts, sorted, 1, os, policy, side, 0, [&](int piece, const double* tp, std::size_t n, Vec<D>* o) {
      const auto P = static_cast<std::size_t>(piece);
      const double* c = coefficients_.data() + P * per_piece;
      if (rational_)
        run_points_dispatched<D, D + 1>(c, degree_, centres_[P], inverse_radii_[P], tp, n, o);
      else
        run_points_dispatched<D, D>(c, degree_, centres_[P], inverse_radii_[P], tp, n, o);
    });
  };
  // Chunks: a sorted one by runs of pieces, any other by blocks of points each in its piece.
  constexpr std::size_t chunk = 256;
  std::vector<Vec<D>> grouped_points;  // the grouped chunks' results, zeroed once, not per chunk
  for (std::size_t i0 = 0; i0 < t.size(); i0 += chunk) {
    const std::size_t n = std::min(chunk, t.size() - i0);
    const auto ts = t.subspan(i0, n);
    const auto os = out.subspan(i0, n);
    if (ascending(ts)) {
      runs(ts, true, os);
      continue;
    }
#ifdef CASTEL_BATCH_AVX2
    if (!lanes_.empty() && avx2_on()) {
      const bool right = side == Side::right;
      for (std::size_t i = 0; i < n;) {
        const std::size_t m = n - i;
        i += rational_ ? horner_lanes_dispatched<D, D + 1>(lanes_.data(), piece_count(), degree_, breaks_.data(),
                                                           right, &ts[i], m, &os[i])
                       : horner_lanes_dispatched<D, D>(lanes_.data(), piece_count(), degree_, breaks_.data(), right,
                                                       &ts[i], m, &os[i]);
        // The block it stopped at (the policy's path) or the last 1 to 3 points.
        const std::size_t rest = std::min<std::size_t>(4, n - i);
        runs(ts.subspan(i, rest), false, os.subspan(i, rest));
        i += rest;
      }
      continue;
    }
#endif
    if (static_cast<std::size_t>(piece_count()) <= few_pieces && n == chunk && within(ts)) {
      grouped_points.resize(chunk);
      grouped(ts, os, grouped_points.data(), side, [&](std::size_t P, const double* tp, std::size_t m, Vec<D>* o) {
        const double* c = coefficients_.data() + P * per_piece;
        if (rational_)
          run_points_dispatched<D, D + 1>(c, degree_, centres_[P], inverse_radii_[P], tp, m, o);
        else
          run_points_dispatched<D, D>(c, degree_, centres_[P], inverse_radii_[P], tp, m, o);
      });
      continue;
    }
    std::size_t i = 0;
    for (; i + block <= n; i += block) {
      const double* c[block];
      double centre[block], inverse_radius[block];
      bool inside = true;
      for (std::size_t l = 0; l < block; ++l) inside = inside && ts[i + l] >= first_ && ts[i + l] <= last_;
      if (!inside) {  // the policy's path, point by point
        runs(ts.subspan(i, block), false, os.subspan(i, block));
        continue;
      }
      int pieces[block];
      locate_scattered(&ts[i], side, pieces);
      for (std::size_t l = 0; l < block; ++l) {
        const auto P = static_cast<std::size_t>(pieces[l]);
        c[l] = coefficients_.data() + P * per_piece;
        centre[l] = centres_[P];
        inverse_radius[l] = inverse_radii_[P];
      }
      if (rational_)
        horner_scattered_dispatched<D, D + 1>(c, degree_, centre, inverse_radius, &ts[i], &os[i]);
      else
        horner_scattered_dispatched<D, D>(c, degree_, centre, inverse_radius, &ts[i], &os[i]);
    }
    if (i < n) runs(ts.subspan(i), false, os.subspan(i));
  }
}

template <int D>
void BSplineEvaluator<D>::derivatives(std::span<const double> t, int k, std::span<Vec<D>> out,
                                      Extrapolation policy, Side side) const {
  if (k < 0) throw Error("derivative order k = " + std::to_string(k) + " must be >= 0");
  const auto stride = static_cast<std::size_t>(k) + 1;
  if (out.size() != t.size() * stride)
    throw Error("out: " + std::to_string(t.size() * stride) + " vectors are needed (k + 1 = " +
                std::to_string(stride) + " per parameter), got " + std::to_string(out.size()));
  const std::size_t per_block = derivative_coefficients_.size() / static_cast<std::size_t>(piece_count());
  const auto kernel = [&](int piece, const double* ts, std::size_t n, Vec<D>* o) {
    const auto P = static_cast<std::size_t>(piece);
    const double* c = derivative_coefficients_.data() + P * per_block;
    if (rational_)
      run_derivatives<D, D + 1>(c, degree_, k, centres_[P], inverse_radii_[P], ts, n, o);
    else
      run_derivatives<D, D>(c, degree_, k, centres_[P], inverse_radii_[P], ts, n, o);
  };
  constexpr std::size_t chunk = 256;
  for (std::size_t i0 = 0; i0 < t.size(); i0 += chunk) {
    const std::size_t n = std::min(chunk, t.size() - i0);
    const auto ts = t.subspan(i0, n);
    for_each_run(ts, ascending(ts), stride, out.subspan(i0 * stride, n * stride), policy, side, k, kernel);
  }
}

template <int D>
Vec<D> BSplineEvaluator<D>::evaluate(double t, Extrapolation policy, Side side) const {
  Vec<D> point;
  evaluate(std::span(&t, 1), std::span(&point, 1), policy, side);
  return point;
}

template class BSplineEvaluator<2>;
template class BSplineEvaluator<3>;

namespace detail {

bool batch_evaluation_avx2() { return avx2_on(); }

bool set_batch_evaluation_avx2(bool allowed) {
  avx2_on() = allowed && cpu_has_avx2();
  return avx2_on();
}

}  // namespace detail

}  // namespace castel
