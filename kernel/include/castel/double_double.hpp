// Double-double ("double-word") arithmetic: a value held as an unevaluated sum hi + lo of two
// doubles, |lo| <= ulp(hi) / 2, about 106 bits. Built on the error-free transformations
// TwoSum (Knuth, TAOCP vol. 2, §4.2.2) and TwoProd by fused multiply-add; the sum, product
// and quotient follow Joldes, Muller and Popescu 2017, "Tight and rigorous error bounds for
// basic building blocks of double-word arithmetic" (ACM TOMS 44(2)): relative errors of a few
// u^2, u = 2^-53 (3u^2 for the sum, AccurateDWPlusDW;
// the product drops x.lo y.lo, the quotient takes one correction step on the remainder:
// within about 8u^2 and 15u^2).
// Valid while no intermediate overflows or falls below 2^-969 (no underflow of lo).
#pragma once

#include <cmath>

namespace castel {

struct DoubleDouble {
  double hi = 0, lo = 0;

  DoubleDouble() = default;
  DoubleDouble(double x) : hi(x) {}  // NOLINT: exact, so implicit
  DoubleDouble(double h, double l) : hi(h), lo(l) {}

  /// The double nearest to hi + lo (hi itself, since the pair is normalised; a tie of
  /// hi + lo exactly halfway between two doubles may round either way).
  double value() const { return hi; }
};

namespace dd {

/// a + b = s + e exactly (Knuth's TwoSum, no condition on the magnitudes).
inline DoubleDouble two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// a + b = s + e exactly when |a| >= |b| (Dekker's Fast2Sum).
inline DoubleDouble fast_two_sum(double a, double b) {
  const double s = a + b;
  return {s, b - (s - a)};
}

/// a b = p + e exactly: one fused multiply-add where the target has it; elsewhere (the
/// default x86-64 build, where std::fma is a library call) Dekker's product on Veltkamp's
/// halves (Dekker 1971), exact while |a|, |b| < 2^995.
inline DoubleDouble two_product(double a, double b) {
  const double p = a * b;
#if defined(__FMA__) || defined(__aarch64__)
  return {p, std::fma(a, b, -p)};
#else
  constexpr double split = 134217729.0;  // 2^27 + 1
  const double ca = split * a, cb = split * b;
  const double ah = ca - (ca - a), al = a - ah, bh = cb - (cb - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
#endif
}

}  // namespace dd

inline DoubleDouble operator+(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble s = dd::two_sum(x.hi, y.hi), t = dd::two_sum(x.lo, y.lo);
  const DoubleDouble v = dd::fast_two_sum(s.hi, s.lo + t.hi);
  return dd::fast_two_sum(v.hi, v.lo + t.lo);
}

inline DoubleDouble operator-(const DoubleDouble& x) { return {-x.hi, -x.lo}; }
inline DoubleDouble operator-(const DoubleDouble& x, const DoubleDouble& y) { return x + -y; }

inline DoubleDouble operator*(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble c = dd::two_product(x.hi, y.hi);
  return dd::fast_two_sum(c.hi, c.lo + (x.hi * y.lo + x.lo * y.hi));
}

inline DoubleDouble operator/(const DoubleDouble& x, const DoubleDouble& y) {
  const double q = x.hi / y.hi;
  const DoubleDouble r = x - y * DoubleDouble(q);  // the remainder, nearly exact
  return dd::fast_two_sum(q, (r.hi + r.lo) / y.hi);
}

inline DoubleDouble& operator+=(DoubleDouble& x, const DoubleDouble& y) { return x = x + y; }
inline DoubleDouble& operator-=(DoubleDouble& x, const DoubleDouble& y) { return x = x - y; }

}  // namespace castel
