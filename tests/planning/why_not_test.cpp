// "Why not" answers: who holds each stuck part, where the fewest do, and what would free it.
#include "planning/why_not.h"

#include "blocking/blocking_table.h"
#include "blocking/cone_table.h"
#include "model/assembly_io.h"
#include "pipeline/assembly_problem.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

// a and b hook into each other along both cells (each blocks the other); c is free; base is fixed
// and blocks nothing. Once c is gone, {a, b} are stuck but leave together along either cell.
TEST(WhyNot, HookedPairIsStuckAndWouldLeaveAsASubassembly) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"a", "b", "c", "base"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}, {0, {1, 0, 0}}}, false);
  for (size_t cell : {0, 1}) {
    table->add_blocker(0, cell, Scope::global, 1);
    table->add_blocker(1, cell, Scope::global, 0);
  }
  table->add_blocker(0, 1, Scope::global, 2);  // c is also in a's way along x, until it is gone
  Problem p(table, Scope::global, part_bit(3), Mask::from_word(0b0111), Objective{}, {"", "", "", ""}, std::vector<std::array<double, 3>>(4, {0, 0, 0}));
  WhyNot why = why_not(p);
  EXPECT_EQ(why.residue, Mask::from_word(0b1011));  // a, b, base: c was removable
  ASSERT_EQ(why.stuck.size(), 2u);
  EXPECT_EQ(why.stuck[0].part, 0u);
  ASSERT_EQ(why.stuck[0].blockers.size(), 1u);  // c is gone: only b holds a, in both cells
  EXPECT_EQ(why.stuck[0].blockers[0], (std::pair<size_t, size_t>{1, 2}));
  EXPECT_EQ(why.stuck[0].fewest, Mask::from_word(0b0010));
  ASSERT_TRUE(why.together);
  EXPECT_EQ(why.together->moving, Mask::from_word(0b0011));
  auto lines = why_not_lines(p, why);
  EXPECT_TRUE(has_line(lines, "a: blocked in all 2 directions by b in 2")) << lines.front();
  EXPECT_TRUE(has_line(lines, "a would leave along (0, 0, 1) without b (leave it out: `exclude: b`)"));
  EXPECT_TRUE(has_line(lines, "{a, b} leave together along (0, 0, 1): allow subassembly steps (`subassemblies`)"));
  EXPECT_TRUE(has_line(lines, "a finite direction set was used"));
  nlohmann::json j = why_not_json(p, why);
  EXPECT_EQ(j["stuck"][0]["blockers"][0]["part"], "b");
  EXPECT_EQ(j["together"]["moving"], nlohmann::json({"a", "b"}));
}

// A part held only by a fixed one: the hint is to drop it from the fixed parts, not to exclude it.
TEST(WhyNot, HeldByAFixedPartSaysSo) {
  auto table = std::make_shared<BlockingTable>(std::vector<std::string>{"pin", "frame"},
                                               std::vector<DirectionCell>{{0, {0, 0, 1}}}, false);
  table->add_blocker(0, 0, Scope::global, 1);
  Problem p(table, Scope::global, part_bit(1), Mask::from_word(0b01), Objective{}, {"", ""}, std::vector<std::array<double, 3>>(2, {0, 0, 0}));
  WhyNot why = why_not(p);
  ASSERT_EQ(why.stuck.size(), 1u);
  EXPECT_FALSE(why.together);  // a fixed part never moves with others
  EXPECT_TRUE(has_line(why_not_lines(p, why), "pin would leave along (0, 0, 1) without frame (fixed: drop it from `fixed`)"));
}

// The interlocked three on continuous cells: every part stuck, no subassembly leaves (interlocked),
// and the cup is what holds core and lid where the fewest parts are in the way.
TEST(WhyNot, InterlockedThreeOnContinuousCells) {
  Assembly a = load_assembly(test::dataset("interlocked-three/assembly.yaml"));
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, {}));
  Problem p = make_problem(a, table, {});
  WhyNot why = why_not(p);
  ASSERT_EQ(why.stuck.size(), 3u);
  EXPECT_FALSE(why.together);
  for (const StuckPart& s : why.stuck) {
    size_t total = 0;
    for (const auto& [q, n] : s.blockers) total = std::max(total, n);
    EXPECT_EQ(total, table->cell_count()) << a.parts[s.part].name;  // someone blocks it in every cell
  }
  EXPECT_TRUE(has_line(why_not_lines(p, why), "core would leave along"));
}

}  // namespace
}  // namespace apart
