#include "core/integer_vector.h"
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace apart {
namespace {

int gmp_sign(const IntegerVector& a, const IntegerVector& b) {
  mpz_class d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return sgn(d);
}

// The 128-bit path must give GMP's answer, at the edge of its range too (2^62 - 1) and beyond
// it (where it hands over to GMP).
TEST(IntegerVector, FastDotSignEqualsGmp) {
  std::mt19937_64 rng(7);
  const mpz_class edge = (mpz_class(1) << 62) - 1;
  for (int bits : {3, 20, 40, 61, 62, 63, 90}) {
    for (int trial = 0; trial < 2000; ++trial) {
      auto coordinate = [&] {
        mpz_class c = static_cast<unsigned long>(rng() & (bits >= 64 ? ~0ULL : (1ULL << bits) - 1));
        if (bits > 64) c = (c << (bits - 64)) + static_cast<unsigned long>(rng());
        if (trial % 7 == 0) c = edge;
        return rng() % 2 ? c : mpz_class(-c);
      };
      IntegerVector a(coordinate(), coordinate(), coordinate()), b(coordinate(), coordinate(), coordinate());
      EXPECT_EQ(sign_of_dot(a, b), gmp_sign(a, b)) << bits << " bits";
    }
  }
  EXPECT_TRUE(IntegerVector(edge, 0, 0).fits_small());
  EXPECT_FALSE(IntegerVector(mpz_class(edge + 1), 0, 0).fits_small());
  // Exact zero with large products that cancel.
  IntegerVector a(edge, edge, 0), b(edge, mpz_class(-edge), 5);
  EXPECT_EQ(sign_of_dot(a, b), 0);
}

// Past 62 bits the sign comes from doubles unless their rounding could change it. Products of
// 200-bit coordinates that cancel to 0, to +-1 or to a few hundred bits (far below the rounding
// of the products) must still get GMP's sign; so must coordinates past the doubles' 480 bits.
TEST(IntegerVector, FilteredDotSignEqualsGmpWhereTheProductsCancel) {
  gmp_randclass random(gmp_randinit_default);
  random.seed(11);
  int near_zero = 0;
  for (int bits : {70, 200, 470, 500}) {
    for (int trial = 0; trial < 1500; ++trial) {
      auto coordinate = [&] {
        mpz_class c = random.get_z_bits(bits);
        return trial % 2 ? c : mpz_class(-c);
      };
      const IntegerVector a(coordinate(), coordinate(), coordinate()), c(coordinate(), coordinate(), coordinate());
      // b = a x c + e: a . b = a . e, tiny against the products a_i (a x c)_i.
      const mpz_class e0 = trial % 3 == 0 ? mpz_class(0) : mpz_class(static_cast<long>(trial % 5) - 2);
      const mpz_class e1 = trial % 4 == 0 ? random.get_z_bits(bits / 2) : mpz_class(0);
      const IntegerVector b(a[1] * c[2] - a[2] * c[1] + e0, a[2] * c[0] - a[0] * c[2] + e1, a[0] * c[1] - a[1] * c[0]);
      near_zero += gmp_sign(a, b) == 0 || abs(mpz_class(a[0] * b[0] + a[1] * b[1] + a[2] * b[2])) < (mpz_class(1) << (bits * 2));
      EXPECT_EQ(sign_of_dot(a, b), gmp_sign(a, b)) << bits << " bits";
      EXPECT_EQ(sign_of_dot(b, a), gmp_sign(a, b)) << bits << " bits";
      EXPECT_EQ(sign_of_dot(a, c), gmp_sign(a, c)) << bits << " bits";
    }
  }
  EXPECT_GT(near_zero, 5000);  // the cases the filter must hand over were made
}

TEST(IntegerVector, NeedsIntegerCoordinates) {
  EXPECT_THROW(IntegerVector(Vec3{Rational(1, 2), 0, 0}), std::invalid_argument);
  EXPECT_EQ(IntegerVector(Vec3{3, -4, 5}).to_vec(), (Vec3{3, -4, 5}));
}

TEST(ParallelFor, EveryJobOnceAndTheFirstErrorRethrown) {
  std::vector<int> hits(1000, 0);
  parallel_for(hits.size(), [&](size_t i) { hits[i]++; }, 2);
  for (int h : hits) EXPECT_EQ(h, 1);
  try {
    parallel_for(100, [](size_t i) { if (i == 17 || i == 60) throw std::runtime_error(std::to_string(i)); }, 2);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "17");
  }
}

}  // namespace
}  // namespace apart
