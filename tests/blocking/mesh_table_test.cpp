#include "blocking/mesh_table.h"
#include "datasets/families.h"

#include "core/error.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

// Directions run in parallel; the table must not depend on how many threads ran them.
TEST(MeshTable, SameTableOnOneThreadAndOnTwo) {
  Assembly a = datasets::woodpile(6);
  MeshTableOptions one, two;
  one.threads = 1, two.threads = 2;
  BlockingTable t1 = build_mesh_table(a, cube_directions(3), one), t2 = build_mesh_table(a, cube_directions(3), two);
  ASSERT_EQ(t1.cell_count(), t2.cell_count());
  size_t blockers = 0;
  for (size_t c = 0; c < t1.cell_count(); ++c)
    for (size_t p = 0; p < t1.part_count(); ++p)
      for (Scope s : {Scope::global, Scope::local}) {
        EXPECT_EQ(t1.blockers(p, c, s), t2.blockers(p, c, s));
        blockers += t1.blockers(p, c, s).count();
      }
  EXPECT_GT(blockers, 0u);
}

// Small coordinates are decided on 128-bit integers, larger ones by the interval filter, and
// where doubles cannot hold the coordinates (the filter cannot sign a coplanar contact's zero)
// on GMP integers: a woodpile, scaled by 2^20 + 3 and by 2^62 + 1 and moved by a third, gives
// one table on all three paths.
Assembly scaled(Assembly a, const Rational& factor) {
  const Rational shift(1, 3);
  for (Part& part : a.parts)
    for (TriangleMesh& mesh : part.solids)
      for (Vec3& v : mesh.vertices) v = {v.x * factor + shift, v.y * factor - shift, v.z * factor + shift};
  place_geometry(a);
  return a;
}

TEST(MeshTable, SmallLargeAndHugeCoordinatesGiveOneTable) {
  const Assembly small = datasets::woodpile(9);
  MeshTableStats small_stats, large_stats, huge_stats;
  const BlockingTable t1 = build_mesh_table(small, cube_directions(3), {}, &small_stats);
  const BlockingTable t2 = build_mesh_table(scaled(small, Rational(1048579)), cube_directions(3), {}, &large_stats);
  const BlockingTable t3 = build_mesh_table(scaled(small, Rational(mpz_class("4611686018427387905"))), cube_directions(3), {}, &huge_stats);
  EXPECT_EQ(t1, t2);
  EXPECT_EQ(t1, t3);
  EXPECT_GT(small_stats.face_pairs, 0u);
  EXPECT_EQ(small_stats.small_integers, small_stats.face_pairs);
  EXPECT_EQ(small_stats.exact, 0u);
  // (Candidate counts differ a little: the boxes of huge coordinates are rounded outwards.)
  for (const MeshTableStats* s : {&large_stats, &huge_stats}) {
    EXPECT_GE(s->face_pairs, small_stats.face_pairs);
    EXPECT_EQ(s->small_integers, 0u);
  }
  EXPECT_GT(huge_stats.exact, 0u);
}

// The 128-bit path against the filter and GMP on the same coordinates, where the filter has to
// give up at times (log cabin: half-height notches; plate holes; not on the cube grid).
TEST(MeshTable, SmallIntegersAgreeWithTheFilterAndGmp) {
  size_t gmp = 0;
  for (const Assembly& a : {datasets::log_cabin(12), datasets::bolted_plates(2, 3), datasets::cube_grid(3)}) {
    MeshTableOptions plain;
    plain.small_integers = false;
    MeshTableStats fast_stats, plain_stats;
    const BlockingTable fast = build_mesh_table(a, cube_directions(3), {}, &fast_stats);
    const BlockingTable slow = build_mesh_table(a, cube_directions(3), plain, &plain_stats);
    EXPECT_EQ(fast, slow) << a.source;
    EXPECT_EQ(fast_stats.small_integers, fast_stats.face_pairs) << a.source;
    EXPECT_EQ(plain_stats.small_integers, 0u) << a.source;
    gmp += plain_stats.exact;
  }
  EXPECT_GT(gmp, 0u);  // the GMP path ran too
}

}  // namespace
}  // namespace apart

namespace apart {
namespace {

// Past 4,096 parts a projection keeps only the pairs it meets (no byte per part pair): on a
// 17 x 17 x 17 grid of unit cubes (4,913) and on the 16^3 grid below that size, each cube along
// each axis is blocked by exactly the cubes ahead of it in its row, locally by the next one
// (neighbours beside it slide along their shared faces).
void expect_rows(int k) {
  const Assembly a = datasets::cube_grid(k);
  const std::vector<Vec3> axes = axis_directions(3);
  const BlockingTable t = build_mesh_table(a, axes);
  auto index = [k](int x, int y, int z) { return static_cast<size_t>((x * k + y) * k + z); };
  size_t checked = 0;
  for (size_t c = 0; c < axes.size(); ++c) {
    const Vec3& d = t.cells()[c].representative;
    const int axis = d.x != 0 ? 0 : d.y != 0 ? 1 : 2, sense = (d[axis] > 0) ? 1 : -1;
    for (int x = 0; x < k; ++x)
      for (int y = 0; y < k; ++y)
        for (int z = 0; z < k; ++z) {
          std::array<int, 3> at{x, y, z};
          PartSet global(t.part_count()), local(t.part_count());
          for (int s = at[axis] + sense; s >= 0 && s < k; s += sense) {
            std::array<int, 3> b = at;
            b[axis] = s;
            global.set(index(b[0], b[1], b[2]));
            if (s == at[axis] + sense) local.set(index(b[0], b[1], b[2]));
          }
          const size_t p = index(x, y, z);
          ASSERT_EQ(t.blockers(p, c, Scope::global), global) << a.parts[p].name << " along " << d;
          ASSERT_EQ(t.blockers(p, c, Scope::local), local) << a.parts[p].name << " along " << d;
          ++checked;
        }
  }
  EXPECT_EQ(checked, 6u * static_cast<size_t>(k * k * k));
}

TEST(MeshTable, PastFourThousandPartsOnlyThePairsMetAreKept) {
  expect_rows(16);
  expect_rows(17);
}

// The memory limit holds the table as it is filled, on the bytes it holds (its rows as indices
// or bits): half of what the whole table takes is refused, all of it gives the same table.
TEST(MeshTable, TheMemoryLimitHoldsAsTheTableIsFilled) {
  const Assembly a = datasets::cube_grid(5);
  const BlockingTable t = build_mesh_table(a, axis_directions(3));
  const double need = t.bytes();
  MeshTableOptions half, whole;
  half.memory_limit_bytes = need / 2, whole.memory_limit_bytes = need;
  EXPECT_THROW(build_mesh_table(a, axis_directions(3), half), LimitError);
  EXPECT_EQ(build_mesh_table(a, axis_directions(3), whole), t);
}

}  // namespace
}  // namespace apart
