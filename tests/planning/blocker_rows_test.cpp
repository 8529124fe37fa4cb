#include "planning/blocker_rows.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace apart {
namespace {

// The same random table read as masks and as lists: every question the searches ask gets the
// same answer, the part itself never counts as its own blocker, and cells with equal blockers
// are recognised as equal (and hash alike) both ways. 150 parts: three words a mask, so the
// rows cross the table's own threshold between indices and bits (6 blockers) too.
TEST(BlockerRows, ListsAndMasksAnswerAlike) {
  const size_t parts = 150, cells = 6;
  std::vector<std::string> names;
  for (size_t p = 0; p < parts; ++p) names.push_back("p" + std::to_string(p));
  std::vector<DirectionCell> directions;
  for (size_t c = 0; c < cells; ++c) directions.push_back({0, Vec3{Rational(static_cast<long>(c + 1)), 0, 1}});
  BlockingTable table(names, directions, false);
  std::mt19937 random(11);
  std::vector<std::vector<uint32_t>> first;
  for (size_t c = 0; c < cells; ++c) {
    std::vector<std::vector<uint32_t>> rows(2 * parts);
    if (c == 4) {
      rows = first;  // cell 4 repeats cell 0
    } else {
      for (size_t r = 0; r < 2 * parts; ++r) {
        const size_t density = random() % 4;  // none, a few, a dozen, most
        const size_t chance = density == 0 ? 0 : density == 1 ? 3 : density == 2 ? 12 : 120;
        for (size_t q = 0; q < parts; ++q)
          if (random() % parts < chance) rows[r].push_back(static_cast<uint32_t>(q));  // itself too, sometimes
      }
    }
    if (c == 0) first = rows;
    table.set_cell(c, rows);
  }
  const BlockerRows masks(table, Scope::global, false), lists(table, Scope::global, true);
  ASSERT_FALSE(masks.listed());
  ASSERT_TRUE(lists.listed());
  for (size_t c = 0; c < cells; ++c)
    for (size_t p = 0; p < parts; ++p) {
      Mask want;
      table.for_each_blocker(p, c, Scope::global, [&](size_t b) {
        if (b != p) want.insert(b);
      });
      for (const BlockerRows* rows : {&masks, &lists}) {
        ASSERT_EQ(rows->of(p, c), want) << c << " " << p;
        ASSERT_EQ(rows->count(p, c), want.count());
        Mask visited;
        size_t last = Mask::npos;
        rows->for_each(p, c, [&](size_t b) {
          EXPECT_TRUE(last == Mask::npos || b > last);
          visited.insert(b), last = b;
        });
        ASSERT_EQ(visited, want);
      }
      for (int trial = 0; trial < 8; ++trial) {
        Mask set;
        for (size_t q = 0; q < parts; ++q)
          if (random() % 10 < static_cast<unsigned>(trial)) set.insert(q);
        ASSERT_EQ(masks.meets(p, c, set), want.intersects(set));
        ASSERT_EQ(lists.meets(p, c, set), want.intersects(set));
        ASSERT_EQ(masks.within(p, c, set), want & set);
        ASSERT_EQ(lists.within(p, c, set), want & set);
      }
    }
  for (size_t a = 0; a < cells; ++a)
    for (size_t b = 0; b < cells; ++b) {
      const bool same = (a == b) || (a % 4 == 0 && b % 4 == 0 && a < 5 && b < 5);  // 0 and 4
      EXPECT_EQ(masks.same_cells(a, b), same) << a << " " << b;
      EXPECT_EQ(lists.same_cells(a, b), same) << a << " " << b;
    }
  EXPECT_EQ(masks.cell_hash(0), masks.cell_hash(4));
  EXPECT_EQ(lists.cell_hash(0), lists.cell_hash(4));
  EXPECT_NE(lists.cell_hash(0), lists.cell_hash(1));
}

}  // namespace
}  // namespace apart
