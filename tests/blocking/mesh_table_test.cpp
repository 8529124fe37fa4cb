#include "blocking/mesh_table.h"
#include "datasets/families.h"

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

}  // namespace
}  // namespace apart
