// The integer-coordinate fast paths against plain rational arithmetic: volume, degenerate faces
// and self-intersections must give the exact same answers on coordinates that take either path.
#include "model/integer_coordinates.h"

#include "geometry/internal/solid_checks.h"
#include "model/check_topology.h"
#include "model/mesh.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

// The test's own six-fold signed volume, rational all the way.
Rational reference_volume(const TriangleMesh& m) {
  Rational sum = 0;
  for (const auto& t : m.triangles) sum += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]]));
  return sum;
}

TriangleMesh mapped(const TriangleMesh& m, auto&& f) {
  TriangleMesh out = m;
  for (Vec3& p : out.vertices) p = f(p);
  return out;
}

// A random triangle soup (the volume formula is a sum over triangles; closedness does not matter).
TriangleMesh random_soup(std::mt19937& rng, size_t points, size_t triangles, auto&& coordinate) {
  TriangleMesh m;
  for (size_t i = 0; i < points; ++i) m.vertices.push_back({coordinate(), coordinate(), coordinate()});
  std::uniform_int_distribution<uint32_t> index(0, static_cast<uint32_t>(points - 1));
  for (size_t i = 0; i < triangles; ++i) m.triangles.push_back({index(rng), index(rng), index(rng)});
  return m;
}

TEST(IntegerCoordinates, DecimalsShareAPowerOfTen) {
  std::vector<Vec3> v = {{Rational(1, 10), Rational(-3, 4), 2}, {0, Rational(1, 1000), Rational(7, 20)}};
  auto integers = integer_coordinates(v, 40);
  ASSERT_TRUE(integers);
  EXPECT_EQ(integers->denominator, 1000);
  EXPECT_EQ(integers->points[0], (std::array<int64_t, 3>{100, -750, 2000}));
  EXPECT_EQ(integers->points[1], (std::array<int64_t, 3>{0, 1, 350}));
  EXPECT_EQ(integers->bits, 11);  // 2000 < 2^11
  // Too big for the bits asked, or a denominator beyond them: the rational code decides.
  EXPECT_FALSE(integer_coordinates({{Rational(mpz_class(1) << 45), 0, 0}}, 40));
  EXPECT_TRUE(integer_coordinates({{Rational(mpz_class(1) << 45), 0, 0}}, 53));
  EXPECT_FALSE(integer_coordinates({{Rational(1, 3), Rational(1, mpz_class("2305843009213693951")), 0}}, 53));
  EXPECT_THROW(integer_coordinates(v, 63), std::invalid_argument);
}

TEST(IntegerCoordinates, VolumeEqualsTheRationalSumOnEveryPath) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> digits(-999999999, 999999999);
  std::uniform_int_distribution<long> small(-50, 50), near_limit(-(1l << 39), 1l << 39);
  std::uniform_int_distribution<int> denominator(1, 12);
  const mpz_class large_prime("2305843009213693951");  // 2^61 - 1: no small common denominator
  for (int round = 0; round < 20; ++round) {
    // Decimals with 6 places (the integer path).
    TriangleMesh decimals = random_soup(rng, 40, 200, [&] { return Rational(digits(rng), 1000000); });
    EXPECT_EQ(six_signed_volume(decimals), reference_volume(decimals));
    // Small fractions p/q, q <= 12 (common denominator 27720: the integer path).
    TriangleMesh fractions = random_soup(rng, 30, 150, [&] { return Rational(small(rng), denominator(rng)); });
    EXPECT_EQ(six_signed_volume(fractions), reference_volume(fractions));
    // The same divided by a large prime (the rational path): the volume scales by its cube.
    TriangleMesh scaled = mapped(fractions, [&](const Vec3& p) { return Rational(1, large_prime) * p; });
    EXPECT_EQ(six_signed_volume(scaled), reference_volume(scaled));
    EXPECT_EQ(six_signed_volume(scaled) * large_prime * large_prime * large_prime, six_signed_volume(fractions));
  }
  // Integers near 2^39: each triple product near 2^120, so 128-bit partial sums overflow and
  // must be carried into the GMP sum.
  TriangleMesh big = random_soup(rng, 20, 5000, [&] { return Rational(near_limit(rng)); });
  EXPECT_EQ(six_signed_volume(big), reference_volume(big));
  // Every triangle the same, all adding up: the sum passes 2^127 many times over.
  TriangleMesh same;
  const long m = (1l << 40) - 1;
  same.vertices = {{m, 0, 0}, {0, m, 0}, {0, 0, m}};
  same.triangles.assign(100000, {0, 1, 2});
  EXPECT_EQ(six_signed_volume(same), Rational(mpz_class(m) * m * m * 100000));
}

TEST(IntegerCoordinates, DegenerateFacesOnEitherPath) {
  // A tetrahedron with one extra flat triangle: collinear corners at decimal and at
  // huge-denominator coordinates are found the same.
  auto flat_case = [](const Rational& unit) {
    TriangleMesh m;
    m.vertices = {{0, 0, 0}, {unit, 0, 0}, {0, unit, 0}, {0, 0, unit}, {2 * unit, 0, 0}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 1, 4}};
    return m;
  };
  for (const Rational& unit : {Rational(1, 10), Rational(1, mpz_class("2305843009213693951"))}) {
    Findings f = check_mesh_topology(flat_case(unit));
    bool degenerate = false;
    for (const Finding& x : f) degenerate = degenerate || (x.defect == Defect::degenerate_face && x.detail.rfind("1 degenerate", 0) == 0);
    EXPECT_TRUE(degenerate) << format_rational(unit);
  }
}

TEST(IntegerCoordinates, SelfIntersectionsAgreeOnEitherPath) {
  // Two tetrahedra through each other as one solid, and one whose faces touch back to back.
  TriangleMesh knot;
  knot.vertices = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {1, 1, -1}};
  knot.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {4, 5, 6}, {4, 6, 7}, {4, 7, 5}, {5, 7, 6}};
  const mpz_class large_prime("2305843009213693951");
  std::mt19937 rng(3);
  std::uniform_int_distribution<long> shift(-1000, 1000);
  for (int round = 0; round < 10; ++round) {
    Vec3 offset{Rational(shift(rng), 100), Rational(shift(rng), 100), Rational(shift(rng), 100)};
    TriangleMesh decimal = mapped(knot, [&](const Vec3& p) { return Rational(3, 10) * p + offset; });
    TriangleMesh rational = mapped(decimal, [&](const Vec3& p) { return Rational(1, large_prime) * p; });
    ASSERT_TRUE(integer_coordinates(decimal.vertices, 53));
    ASSERT_FALSE(integer_coordinates(rational.vertices, 53));
    auto a = internal::self_intersections(decimal), b = internal::self_intersections(rational);
    EXPECT_GT(a.pairs, 0u);
    EXPECT_EQ(a.pairs, b.pairs);
    EXPECT_EQ(a.touching, b.touching);
  }
  // Back-to-back touching: two unit boxes sharing the face x = 1, as one solid.
  TriangleMesh twin = box_mesh({0, 0, 0}, {1, 1, 1});
  TriangleMesh second = box_mesh({1, 0, 0}, {2, 1, 1});
  for (auto t : second.triangles) twin.triangles.push_back({t[0] + 8, t[1] + 8, t[2] + 8});
  twin.vertices.insert(twin.vertices.end(), second.vertices.begin(), second.vertices.end());
  auto d = internal::self_intersections(mapped(twin, [&](const Vec3& p) { return Rational(1, 10) * p; }));
  auto r = internal::self_intersections(mapped(twin, [&](const Vec3& p) { return Rational(1, large_prime) * p; }));
  EXPECT_GT(d.touching, 0u);
  EXPECT_EQ(d.pairs, r.pairs);
  EXPECT_EQ(d.touching, r.touching);
}

}  // namespace
}  // namespace apart
