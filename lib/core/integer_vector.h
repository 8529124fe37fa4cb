// Integer 3-vectors (primitive directions, plane normals) for the many sign evaluations of the
// direction cells and the cone table. Each keeps a 64-bit copy when its coordinates are below
// 2^62 in magnitude, and the dot product of two such vectors is computed exactly in 128 bits
// (products below 2^124, their sum below 2^126); otherwise its sign is read from doubles where
// their rounding cannot change it (a static filter with a proven error bound), else in GMP.
// Exact either way.
#pragma once

#include "core/vector.h"

#include <array>
#include <cstdint>

namespace apart {

class IntegerVector {
 public:
  IntegerVector() = default;
  // `v` must have integer coordinates (a primitive vector, say).
  explicit IntegerVector(const Vec3& v);
  IntegerVector(mpz_class x, mpz_class y, mpz_class z);

  const mpz_class& operator[](size_t i) const { return big_[i]; }
  bool fits_small() const { return fits_; }
  int64_t small(size_t i) const { return small_[i]; }
  Vec3 to_vec() const { return {Rational(big_[0]), Rational(big_[1]), Rational(big_[2])}; }
  friend bool operator==(const IntegerVector& a, const IntegerVector& b) { return a.big_ == b.big_; }
  friend bool operator<(const IntegerVector& a, const IntegerVector& b) { return a.big_ < b.big_; }

 private:
  void make_small();
  friend int sign_of_dot(const IntegerVector& a, const IntegerVector& b);
  std::array<mpz_class, 3> big_;
  std::array<int64_t, 3> small_{};
  bool fits_ = false;
  // The coordinates truncated to doubles, where each has at most 480 bits (no product overflows).
  std::array<double, 3> approx_{};
  bool approximated_ = false;
};

// The sign of a . b, exactly.
int sign_of_dot(const IntegerVector& a, const IntegerVector& b);

}  // namespace apart
