#include "blocking/blocking_table.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

std::vector<DirectionCell> axis_cells(size_t n) {
  std::vector<DirectionCell> cells;
  for (size_t c = 0; c < n; ++c) cells.push_back({0, Vec3{Rational(static_cast<long>(c + 1)), 1, 0}});
  return cells;
}

// A table filled whole graphs at a time (the cone engine's way) and the same one filled bit by
// bit give the same blockers in every cell and compare equal, however their graphs and rows are
// shared; graphs that differ in one row share all the others.
TEST(BlockingTable, GraphsAndRowsAreSharedAndReadBackExactly) {
  const size_t parts = 70, cells = 40;  // two words a row
  std::vector<std::string> names;
  for (size_t p = 0; p < parts; ++p) names.push_back("p" + std::to_string(p));
  std::mt19937 random(5);
  // Cell c: a common base graph with one pair changed per cell, a few cells repeated.
  std::vector<std::vector<std::vector<bool>>> want(cells, std::vector<std::vector<bool>>(2 * parts, std::vector<bool>(parts, false)));
  for (size_t r = 0; r < 2 * parts; ++r)
    for (size_t q = 0; q < parts; ++q) want[0][r][q] = (random() % 3 == 0) && q != r % parts;
  for (size_t c = 1; c < cells; ++c) {
    want[c] = want[c % 7 == 0 ? 0 : c - 1];
    if (c % 7 != 0) {
      const size_t r = random() % (2 * parts), q = random() % parts;
      want[c][r][q] = !want[c][r][q];
    }
  }
  BlockingTable whole(names, axis_cells(cells), false), bits(names, axis_cells(cells), false);
  const size_t words = whole.row_words();
  for (size_t c = 0; c < cells; ++c) {
    std::vector<uint64_t> rows(2 * parts * words, 0);
    for (size_t r = 0; r < 2 * parts; ++r)
      for (size_t q = 0; q < parts; ++q)
        if (want[c][r][q]) {
          rows[r * words + q / 64] |= uint64_t(1) << (q % 64);
          bits.add_blocker(r % parts, c, r < parts ? Scope::global : Scope::local, q);
        }
    whole.set_cell(c, rows.data());
  }
  for (const BlockingTable* t : {&whole, &bits})
    for (size_t c = 0; c < cells; ++c)
      for (size_t r = 0; r < 2 * parts; ++r)
        for (size_t q = 0; q < parts; ++q)
          ASSERT_EQ(t->blocks(q, r % parts, c, r < parts ? Scope::global : Scope::local), want[c][r][q]) << c << " " << r << " " << q;
  EXPECT_TRUE(whole == bits);
  EXPECT_LT(whole.graph_count(), cells);                // the repeated cells share
  EXPECT_LT(whole.row_count(), 2 * parts + 2 * cells);  // each cell adds at most one row
  // A change to a shared graph reaches that cell only; one everywhere reaches every cell.
  const size_t moved = 14;  // shares cell 0's graph
  size_t q = 1;
  while (want[0][0][q]) ++q;  // a part not in part 0's way in cell 0
  whole.add_blocker(0, moved, Scope::global, q);
  whole.remove_blocker(0, moved, Scope::global, q);
  whole.add_blocker(0, moved, Scope::global, q);
  EXPECT_TRUE(whole.blocks(q, 0, moved, Scope::global));
  EXPECT_FALSE(whole.blocks(q, 0, 0, Scope::global));
  EXPECT_FALSE(whole == bits);
  whole.add_blocker_everywhere(5, Scope::local, 69);
  for (size_t c = 0; c < cells; ++c) {
    EXPECT_TRUE(whole.blocks(69, 5, c, Scope::local));
    EXPECT_EQ(whole.blocks(68, 5, c, Scope::local), want[c][parts + 5][68]);
  }
}

}  // namespace
}  // namespace apart
