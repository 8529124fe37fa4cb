#include "blocking/blocking_table.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>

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

// Rows with fewer blockers than twice their words are kept as indices, the others as bits;
// which follows from the row alone. Filled from lists or from bits, by whole graphs or one
// blocker at a time, a row that crosses that line either way reads back the same, and the tables
// compare equal. A 10^4-part table of short rows holds a tenth of its rows' bits at most.
TEST(BlockingTable, RowsAsIndicesOrBitsReadBackAlike) {
  const size_t parts = 130;  // three words a row: up to 5 blockers as indices
  std::vector<std::string> names;
  for (size_t p = 0; p < parts; ++p) names.push_back("p" + std::to_string(p));
  BlockingTable lists(names, axis_cells(2), false), bits(names, axis_cells(2), false), one_by_one(names, axis_cells(2), false);
  std::mt19937 random(3);
  for (size_t c = 0; c < 2; ++c) {
    std::vector<std::vector<uint32_t>> rows(2 * parts);
    std::vector<uint64_t> words(2 * parts * bits.row_words(), 0);
    for (size_t r = 0; r < 2 * parts; ++r) {
      const size_t count = r % 9;  // 0 to 8 blockers: both sides of the line
      std::set<uint32_t> chosen;
      while (chosen.size() < count) chosen.insert(static_cast<uint32_t>(random() % parts));
      rows[r].assign(chosen.begin(), chosen.end());
      for (uint32_t q : chosen) {
        words[r * bits.row_words() + q / 64] |= uint64_t(1) << (q % 64);
        one_by_one.add_blocker(r % parts, c, r < parts ? Scope::global : Scope::local, q);
      }
    }
    lists.set_cell(c, rows);
    bits.set_cell(c, words.data());
    for (size_t r = 0; r < 2 * parts; ++r) {
      const Scope s = r < parts ? Scope::global : Scope::local;
      std::vector<uint32_t> read;
      lists.for_each_blocker(r % parts, c, s, [&](size_t b) { read.push_back(static_cast<uint32_t>(b)); });
      ASSERT_EQ(read, rows[r]) << c << " " << r;
      ASSERT_EQ(lists.blocker_count(r % parts, c, s), rows[r].size());
      for (size_t q = 0; q < parts; ++q)
        ASSERT_EQ(lists.blocks(q, r % parts, c, s), std::binary_search(rows[r].begin(), rows[r].end(), static_cast<uint32_t>(q)));
    }
  }
  EXPECT_TRUE(lists == bits);
  EXPECT_TRUE(lists == one_by_one);
  // Across the line and back: part 5's row (5 blockers) gains a sixth, then loses it.
  size_t q = 0;
  while (lists.blocks(q, 5, 0, Scope::global)) ++q;
  ASSERT_EQ(lists.blocker_count(5, 0, Scope::global), 5u);
  lists.add_blocker(5, 0, Scope::global, q);
  EXPECT_TRUE(lists.blocks(q, 5, 0, Scope::global));
  EXPECT_EQ(lists.blocker_count(5, 0, Scope::global), 6u);
  EXPECT_FALSE(lists == bits);
  lists.remove_blocker(5, 0, Scope::global, q);
  EXPECT_TRUE(lists == bits);
  lists.add_blocker_everywhere(7, Scope::local, 129);
  for (size_t c = 0; c < 2; ++c) EXPECT_TRUE(lists.blocks(129, 7, c, Scope::local));
  EXPECT_THROW(lists.set_cell(0, std::vector<std::vector<uint32_t>>(2 * parts, {3, 2})), std::invalid_argument);

  const size_t many = 10000;
  std::vector<std::string> more;
  for (size_t p = 0; p < many; ++p) more.push_back("q" + std::to_string(p));
  BlockingTable sparse(more, axis_cells(1), false);
  std::vector<std::vector<uint32_t>> rows(2 * many);
  for (size_t p = 0; p + 3 < many; ++p) rows[p] = {uint32_t(p + 1), uint32_t(p + 2), uint32_t(p + 3)}, rows[many + p] = {uint32_t(p + 1)};
  sparse.set_cell(0, rows);
  EXPECT_EQ(sparse.row_count(), 2 * many - 5);  // the last rows are empty, like row 0
  EXPECT_LT(sparse.bytes(), BlockingTable::bytes_for(many, 1, 1, sparse.row_count()) / 10);
}

}  // namespace
}  // namespace apart
