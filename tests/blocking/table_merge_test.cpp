// Parts of a blocking table merged into unions (blocking/table_merge.h): each row the OR of the
// members' rows through the new indices, a union's own members dropped, both scopes; a group list
// that is no partition, or a two-step cell, refused.
#include "blocking/table_merge.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace apart {
namespace {

TEST(TableMerge, AUnionsRowIsItsMembersRowsAndItBlocksWhatAMemberBlocks) {
  // Four parts a, b, c, d; along +x: b blocks a, c blocks b (and touches it), d blocks c; along
  // -x: a blocks d, and c blocks a locally.
  BlockingTable t({"a", "b", "c", "d"}, {DirectionCell{0, Vec3{1, 0, 0}}, DirectionCell{0, Vec3{-1, 0, 0}}}, false);
  t.add_blocker(0, 0, Scope::global, 1);
  t.add_blocker(1, 0, Scope::global, 2);
  t.add_blocker(1, 0, Scope::local, 2);
  t.add_blocker(2, 0, Scope::global, 3);
  t.add_blocker(3, 1, Scope::global, 0);
  t.add_blocker(0, 1, Scope::local, 2);
  // {a, c} as one part "a+c", then b, d.
  const BlockingTable m = merge_table_parts(t, {{0, 2}, {1}, {3}}, {"a+c", "b", "d"});
  ASSERT_EQ(m.part_count(), 3u);
  EXPECT_EQ(m.part_names(), (std::vector<std::string>{"a+c", "b", "d"}));
  EXPECT_TRUE(m.blocks(1, 0, 0, Scope::global)) << "b blocks a, so the union";
  EXPECT_TRUE(m.blocks(2, 0, 0, Scope::global)) << "d blocks c, so the union";
  EXPECT_TRUE(m.blocks(0, 1, 0, Scope::global)) << "c blocks b: the union does";
  EXPECT_TRUE(m.blocks(0, 1, 0, Scope::local));
  EXPECT_FALSE(m.blocks(0, 0, 1, Scope::local)) << "c blocking a is inside the union: gone";
  EXPECT_TRUE(m.blocks(0, 2, 1, Scope::global)) << "a blocks d: the union does";
  size_t bits = 0;
  for (size_t c = 0; c < m.cell_count(); ++c)
    for (Scope s : {Scope::global, Scope::local})
      for (size_t p = 0; p < 3; ++p) bits += m.blockers(p, c, s).count();
  EXPECT_EQ(bits, 5u) << "nothing else";
  EXPECT_TRUE(merge_table_parts(t, {{0}, {1}, {2}, {3}}, {"a", "b", "c", "d"}) == t) << "singletons: the same table";
}

TEST(TableMerge, RefusesWhatIsNoPartitionAndTwoStepCells) {
  BlockingTable t({"a", "b", "c"}, {DirectionCell{0, Vec3{1, 0, 0}}}, false);
  EXPECT_THROW(merge_table_parts(t, {{0, 1}}, {"a+b"}), std::invalid_argument) << "c in no group";
  EXPECT_THROW(merge_table_parts(t, {{0, 1}, {1, 2}}, {"a+b", "b+c"}), std::invalid_argument) << "b twice";
  EXPECT_THROW(merge_table_parts(t, {{0, 1}, {2}}, {"a+b"}), std::invalid_argument) << "a name per group";
  BlockingTable two({"a", "b"}, {DirectionCell{0, Vec3{1, 0, 0}, Vec3{0, 1, 0}}}, false);
  EXPECT_THROW(merge_table_parts(two, {{0, 1}}, {"a+b"}), std::invalid_argument);
}

}  // namespace
}  // namespace apart
