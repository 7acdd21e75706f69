// Decodes fuzz bytes into the raw numbers a constructor takes. Past the end every read gives
// 0, so any input decodes. Reals are mostly "nice" (small integers, eighths, powers of ten up
// to 1e±300) so that the fuzzer reaches valid curves often, and sometimes any 8 bytes as a
// double (NaN, infinities, subnormals included).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "castel/vec.hpp"

namespace castel::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }

  bool flag() { return (byte() & 1) != 0; }

  /// An integer in [lo, hi] (hi - lo < 65536).
  int integer(int lo, int hi) {
    const unsigned v = static_cast<unsigned>(byte()) << 8 | byte();
    return lo + static_cast<int>(v % static_cast<unsigned>(hi - lo + 1));
  }

  double real() {
    const std::uint8_t kind = byte();
    switch (kind % 8) {
      case 0:
      case 1:
      case 2: return static_cast<double>(static_cast<std::int8_t>(byte()));             // -128 .. 127
      case 3: return static_cast<double>(static_cast<std::int16_t>(integer(-32768, 32767))) / 8.0;
      case 4: return special(byte());
      case 5: {                                                                          // m 10^e
        const double m = static_cast<double>(static_cast<std::int8_t>(byte()));
        return m * std::pow(10.0, integer(-310, 310));
      }
      case 6: return static_cast<double>(byte()) / 256.0;                              // in [0, 1)
      default: {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits = bits << 8 | byte();
        double x;
        std::memcpy(&x, &bits, sizeof x);
        return x;
      }
    }
  }

  /// A positive real, mostly, for weights and steps.
  double positive() {
    const double x = real();
    return (byte() & 7) == 0 ? x : std::abs(x);
  }

  template <int D>
  Vec<D> point() {
    Vec<D> p;
    for (std::size_t j = 0; j < D; ++j) p[j] = real();
    return p;
  }

  template <int D>
  std::vector<Vec<D>> points(std::size_t count) {
    std::vector<Vec<D>> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(point<D>());
    return out;
  }

  std::vector<double> reals(std::size_t count) {
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(real());
    return out;
  }

  /// Non-decreasing, mostly: a start and non-negative steps, or raw values (kind & 3 == 0).
  std::vector<double> increasing(std::size_t count) {
    if ((byte() & 3) == 0) return reals(count);
    std::vector<double> out;
    double x = real();
    for (std::size_t i = 0; i < count; ++i) {
      out.push_back(x);
      const std::uint8_t repeat = byte();
      if (repeat % 4 != 0) x += positive();
    }
    return out;
  }

  /// A count in [lo, hi] that the remaining bytes roughly pay for.
  std::size_t count(std::size_t lo, std::size_t hi) {
    return static_cast<std::size_t>(integer(static_cast<int>(lo), static_cast<int>(hi)));
  }

 private:
  static double special(std::uint8_t k) {
    constexpr double values[] = {0.0,
                                 -0.0,
                                 1.0,
                                 -1.0,
                                 0.5,
                                 1e-300,
                                 1e300,
                                 std::numeric_limits<double>::min(),
                                 std::numeric_limits<double>::denorm_min(),
                                 std::numeric_limits<double>::max(),
                                 -std::numeric_limits<double>::max(),
                                 std::numeric_limits<double>::epsilon(),
                                 1.0 + std::numeric_limits<double>::epsilon(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 std::numeric_limits<double>::quiet_NaN(),
                                 1e-16,
                                 1e16,
                                 3.0,
                                 0.1};
    return values[k % (sizeof values / sizeof values[0])];
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace castel::fuzz
