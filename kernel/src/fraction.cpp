#include "castel/fraction.hpp"

#include <limits>
#include <numeric>
#include <utility>

#include "castel/error.hpp"

namespace castel {

namespace {

constexpr std::uint64_t max_magnitude = std::numeric_limits<std::int64_t>::max();

// |x| without the overflow of -INT64_MIN.
std::uint64_t magnitude(std::int64_t x) {
  return x < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(x) : static_cast<std::uint64_t>(x);
}

std::string fraction_text(std::int64_t n, std::int64_t d) {
  return d == 1 ? std::to_string(n) : std::to_string(n) + "/" + std::to_string(d);
}

[[noreturn]] void overflow(const Fraction& a, const char* op, const Fraction& b) {
  throw Error("Fraction overflow: " + a.to_string() + " " + op + " " + b.to_string() +
              " does not fit in 64-bit integers");
}

std::int64_t checked_mul(std::int64_t x, std::int64_t y, const Fraction& a, const char* op,
                         const Fraction& b) {
  std::int64_t r = 0;
  if (__builtin_mul_overflow(x, y, &r)) overflow(a, op, b);
  return r;
}

std::int64_t checked_add(std::int64_t x, std::int64_t y, const Fraction& a, const char* op,
                         const Fraction& b) {
  std::int64_t r = 0;
  if (__builtin_add_overflow(x, y, &r)) overflow(a, op, b);
  return r;
}

// floor(n / d) and the remainder in [0, d), for d > 0, without forming n - r.
std::pair<std::int64_t, std::int64_t> floor_divmod(std::int64_t n, std::int64_t d) {
  const std::int64_t q = n / d, r = n % d;
  return r < 0 ? std::pair{q - 1, r + d} : std::pair{q, r};
}

}  // namespace

Fraction::Fraction(std::int64_t n) : numerator_(n) {
  if (magnitude(n) > max_magnitude)
    throw Error("Fraction: " + std::to_string(n) + " is outside [-INT64_MAX, INT64_MAX]");
}

Fraction::Fraction(std::int64_t n, std::int64_t d) {
  if (d == 0) throw Error("Fraction: denominator is 0 in " + std::to_string(n) + "/0");
  // Reduce the magnitudes first, so that INT64_MIN / -2 still works.
  std::uint64_t un = magnitude(n), ud = magnitude(d);
  const std::uint64_t g = std::gcd(un, ud);
  un /= g;
  ud /= g;
  if (un > max_magnitude || ud > max_magnitude)
    throw Error("Fraction: " + std::to_string(n) + "/" + std::to_string(d) +
                " does not fit in 64-bit integers once reduced");
  const bool negative = (n < 0) != (d < 0);
  numerator_ = negative ? -static_cast<std::int64_t>(un) : static_cast<std::int64_t>(un);
  denominator_ = static_cast<std::int64_t>(ud);
}

double Fraction::to_double() const {
  return static_cast<double>(numerator_) / static_cast<double>(denominator_);
}

std::string Fraction::to_string() const { return fraction_text(numerator_, denominator_); }

Fraction Fraction::operator-() const {
  Fraction r = *this;
  r.numerator_ = -numerator_;  // safe: |numerator| <= INT64_MAX
  return r;
}

Fraction& Fraction::operator+=(const Fraction& o) {
  // a/b + c/d = (a (d/g) + c (b/g)) / ((b/g) d) with g = gcd(b, d), then reduced.
  const std::int64_t g = std::gcd(denominator_, o.denominator_);
  const std::int64_t num =
      checked_add(checked_mul(numerator_, o.denominator_ / g, *this, "+", o),
                  checked_mul(o.numerator_, denominator_ / g, *this, "+", o), *this, "+", o);
  const std::int64_t den = checked_mul(denominator_ / g, o.denominator_, *this, "+", o);
  return *this = Fraction(num, den);
}

Fraction& Fraction::operator-=(const Fraction& o) { return *this += -o; }

Fraction& Fraction::operator*=(const Fraction& o) {
  // Cross-cancel before multiplying: the product of reduced parts is already reduced.
  const std::int64_t g1 = std::gcd(numerator_, o.denominator_);
  const std::int64_t g2 = std::gcd(o.numerator_, denominator_);
  const std::int64_t num = checked_mul(numerator_ / g1, o.numerator_ / g2, *this, "*", o);
  const std::int64_t den = checked_mul(denominator_ / g2, o.denominator_ / g1, *this, "*", o);
  numerator_ = num;
  denominator_ = den;
  return *this;
}

Fraction& Fraction::operator/=(const Fraction& o) {
  if (o.is_zero()) throw Error("Fraction: division by zero: " + to_string() + " / 0");
  return *this *= Fraction(o.denominator_, o.numerator_);
}

std::strong_ordering operator<=>(const Fraction& x, const Fraction& y) {
  // Compare integer parts; on a tie compare the fractional parts r/b and s/d, which is
  // comparing d/s against b/r: the same question one step down the continued fraction.
  std::int64_t a = x.numerator(), b = x.denominator(), c = y.numerator(), d = y.denominator();
  for (;;) {
    const auto [qa, ra] = floor_divmod(a, b);
    const auto [qc, rc] = floor_divmod(c, d);
    if (qa != qc) return qa <=> qc;
    if (ra == 0 && rc == 0) return std::strong_ordering::equal;
    if (ra == 0) return std::strong_ordering::less;
    if (rc == 0) return std::strong_ordering::greater;
    a = d;
    c = b;
    b = rc;
    d = ra;
  }
}

}  // namespace castel
