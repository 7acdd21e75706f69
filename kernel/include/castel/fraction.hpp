// Exact rational numbers with 64-bit numerator and denominator, enough to multiply and
// invert the 4x4 basis matrices of cubic curves without a single rounding (so that
// "M_H is the inverse of the constraint matrix" is checked as an identity, not to 1e-15).
//
// Always reduced, denominator > 0, |numerator| <= INT64_MAX. Any result that does not fit
// raises castel::Error instead of wrapping around.
#pragma once

#include <compare>
#include <cstdint>
#include <string>

namespace castel {

class Fraction {
 public:
  constexpr Fraction() = default;
  /// The integer n / 1; implicit so that matrices can be written with integer literals.
  Fraction(std::int64_t n);  // NOLINT(google-explicit-constructor)
  /// n / d reduced; d == 0 or an unrepresentable result is an Error.
  Fraction(std::int64_t n, std::int64_t d);

  std::int64_t numerator() const { return numerator_; }
  std::int64_t denominator() const { return denominator_; }
  bool is_zero() const { return numerator_ == 0; }

  /// The nearest double to n / d when both are below 2^53 (one rounding, by the division).
  double to_double() const;
  /// "3/4", "-2", "0".
  std::string to_string() const;

  Fraction operator-() const;
  Fraction& operator+=(const Fraction& o);
  Fraction& operator-=(const Fraction& o);
  Fraction& operator*=(const Fraction& o);
  Fraction& operator/=(const Fraction& o);  ///< division by zero is an Error

  friend Fraction operator+(Fraction a, const Fraction& b) { return a += b; }
  friend Fraction operator-(Fraction a, const Fraction& b) { return a -= b; }
  friend Fraction operator*(Fraction a, const Fraction& b) { return a *= b; }
  friend Fraction operator/(Fraction a, const Fraction& b) { return a /= b; }

  /// Reduced form is canonical, so equality is equality of the two integers.
  friend bool operator==(const Fraction&, const Fraction&) = default;
  /// Exact comparison, never overflows (Euclid's algorithm on the continued fractions).
  friend std::strong_ordering operator<=>(const Fraction& a, const Fraction& b);

 private:
  std::int64_t numerator_ = 0;
  std::int64_t denominator_ = 1;
};

}  // namespace castel
