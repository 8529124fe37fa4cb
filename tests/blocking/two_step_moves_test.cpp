// Two-step moves (Giri 2019 rules 1 and 4): the paper's statements on our reconstructions, and a
// property test against an independent check for boxes (per-axis interval overlap along the path).
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/two_step_moves.h"
#include "model/assembly_io.h"
#include "precedence/graphs.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <random>

namespace apart {
namespace {

size_t index_of(const BlockingTable& t, const std::string& name) {
  return static_cast<size_t>(std::find(t.part_names().begin(), t.part_names().end(), name) - t.part_names().begin());
}

PartSet named(const BlockingTable& t, std::initializer_list<const char*> names) {
  PartSet s(t.part_count());
  for (const char* n : names) s.set(index_of(t, n));
  return s;
}

// "The part can be removed first in x+ direction and then followed by y (y+ or y-) direction only
// when parts 6 and 8 are not in the assembly" (section on rule 4, Table 1's part 5).
TEST(TwoStepMoves, ConnectingRodGibLeavesByXThenYOnceP6AndP8AreOut) {
  Assembly a = load_assembly(test::dataset("giri2019-connecting-rod/assembly.yaml"));
  BlockingTable single = build_cone_table(a, axis_directions(3));
  TwoStepStats stats;
  BlockingTable t = with_two_step_moves(single, a, &stats);
  const size_t gib = index_of(t, "p5");
  std::vector<std::string> gib_moves;
  for (size_t c = single.cell_count(); c < t.cell_count(); ++c) {
    const DirectionCell& cell = t.cells()[c];
    if (t.blockers(gib, c, Scope::global).count() == t.part_count() - 1) continue;  // another part's move
    gib_moves.push_back(to_string(cell.first_move) + " " + to_string(cell.representative));
    EXPECT_EQ(t.blockers(gib, c, Scope::global), named(t, {"p6", "p8"}));
  }
  // x+ then y- has the same blockers as x+ then y+: kept once.
  EXPECT_EQ(gib_moves, (std::vector<std::string>{"(4, 0, 0) (0, 1, 0)"}));
  PartSet all = all_parts(t.part_count());
  EXPECT_TRUE(t.removable(gib, all, Scope::global).empty());
  EXPECT_FALSE(t.removable(gib, all & ~named(t, {"p6", "p8"}), Scope::global).empty());
  EXPECT_TRUE(t.removable(gib, all & ~named(t, {"p6"}), Scope::global).empty());
  EXPECT_TRUE(t.removable(gib, all & ~named(t, {"p8"}), Scope::global).empty());
  EXPECT_GT(stats.candidates, stats.added);
}

// A two-step cell is one part's own (blocked by all for the others): it says nothing about who
// touches whom, so Srinivasan's mating adjacents are those of the single translations.
TEST(TwoStepMoves, MatingAdjacentsComeFromSingleTranslationsOnly) {
  Assembly a = load_assembly(test::dataset("giri2019-connecting-rod/assembly.yaml"));
  BlockingTable single = build_cone_table(a, axis_directions(3));
  BlockingTable t = with_two_step_moves(single, a);
  ASSERT_GT(t.cell_count(), single.cell_count());
  PartSet all = all_parts(t.part_count());
  EXPECT_EQ(srinivasan_attributes(t, all, Scope::global, {}).mating_adjacents,
            srinivasan_attributes(single, all, Scope::global, {}).mating_adjacents);
}

// Rule 1: the machine screw, held in its hole along all but z+ and under the handle's arm further
// up than its length, leaves by its own length up, then sideways.
TEST(TwoStepMoves, MachineScrewLeavesUpByItsLengthThenSideways) {
  Assembly a = load_assembly(test::dataset("giri2019-machine-screw/assembly.yaml"));
  BlockingTable single = build_cone_table(a, axis_directions(3));
  const size_t screw = index_of(single, "machine_screw");
  EXPECT_TRUE(single.removable(screw, all_parts(3), Scope::global).empty());
  BlockingTable t = with_two_step_moves(single, a);
  std::vector<size_t> free = t.removable(screw, all_parts(3), Scope::global);
  ASSERT_FALSE(free.empty());
  EXPECT_EQ(t.cells()[free[0]].first_move, (Vec3{0, 0, 14}));
  EXPECT_EQ(t.cells()[free[0]].representative, (Vec3{-1, 0, 0}));  // sideways (x+ runs into the post)
  // The other sideways moves are as free (kept once); x+ is not.
  for (Vec3 v : {Vec3{0, 1, 0}, Vec3{0, -1, 0}}) EXPECT_TRUE(two_step_blockers(a, screw, {0, 0, 14}, v).none());
  EXPECT_EQ(two_step_blockers(a, screw, {0, 0, 14}, {1, 0, 0}), named(t, {"handle"}));
  EXPECT_EQ(two_step_blockers(a, screw, {0, 0, 21}, {-1, 0, 0}), named(t, {"handle"}));  // too far up: the arm
}

// Independent check for boxes: box P moved by s * first (s in [0, 1]), then by first + t * then
// (t >= 0), meets the interior of box Q when some parameter makes every axis's open intervals
// overlap: qmin - pmax < o + d s < qmax - pmin per axis.
bool box_path_hits(const Vec3& pmin, const Vec3& pmax, const Vec3& qmin, const Vec3& qmax, const Vec3& first, const Vec3& then) {
  auto hits = [&](const Vec3& o, const Vec3& d, bool bounded) {
    std::optional<Rational> low, high;  // the open interval where every axis overlaps
    for (int k = 0; k < 3; ++k) {
      Rational a = qmin[k] - pmax[k] - o[k], b = qmax[k] - pmin[k] - o[k];
      if (d[k] == 0) {
        if (!(a < 0 && 0 < b)) return false;
        continue;
      }
      Rational l = a / d[k], h = b / d[k];
      if (d[k] < 0) std::swap(l, h);
      if (!low || l > *low) low = l;
      if (!high || h < *high) high = h;
    }
    if (low && high && !(*low < *high)) return false;
    if (high && !(*high > 0)) return false;
    if (bounded && low && !(*low < 1)) return false;
    return true;
  };
  return hits(Vec3{}, first, true) || hits(first, then, false);
}

TEST(TwoStepMoves, BlockersAgreeWithABoxSweepOnRandomBoxes) {
  std::mt19937 rng(2019);
  size_t checked = 0, blocked = 0;
  const std::vector<Vec3> axes = axis_directions(3);
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<std::pair<Vec3, Vec3>> boxes;
    Assembly a = test::random_boxes(rng, 6, 9, boxes);
    a.source = "random boxes " + std::to_string(trial);
    std::uniform_int_distribution<size_t> axis(0, 5), length(1, 6);
    for (int move = 0; move < 20; ++move) {
      size_t p = static_cast<size_t>(move) % boxes.size();
      Vec3 first = Rational(static_cast<long>(length(rng)), 2) * axes[axis(rng)], then = axes[axis(rng)];
      PartSet b = two_step_blockers(a, p, first, then);
      for (size_t q = 0; q < boxes.size(); ++q) {
        if (q == p) continue;
        ++checked;
        bool expected = box_path_hits(boxes[p].first, boxes[p].second, boxes[q].first, boxes[q].second, first, then);
        blocked += expected;
        EXPECT_EQ(b.test(q), expected) << a.source << " part " << p << " obstacle " << q << " by " << to_string(first) << " then "
                                       << to_string(then);
      }
    }
  }
  EXPECT_GT(blocked, checked / 50);  // both answers occur (about 5 % blocked here)
  EXPECT_LT(blocked, checked);
}

}  // namespace
}  // namespace apart
