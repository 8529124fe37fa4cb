// Problem keeps one cell per distinct blocking graph for the searches (planning/problem.h,
// cell_order): checked against reading every cell of the table, simplest direction first, on
// random tables where many cells repeat a few graphs: each part's first free cell, and the sets
// that leave together (their cells included), after random removals; the direction-changes
// objective keeps every cell. Plans are then the same as over every cell.
#include "planning/problem.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

namespace apart {
namespace {

struct Random {
  std::shared_ptr<BlockingTable> table;
  std::vector<std::string> names;
};

// `cells` cells, each a copy of one of `graphs` random graphs, with directions of mixed sizes.
Random random_table(std::mt19937& rng, size_t n, size_t cells, size_t graphs, double density) {
  Random out;
  for (size_t i = 0; i < n; ++i) out.names.push_back("p" + std::to_string(i));
  std::vector<DirectionCell> directions;
  for (size_t c = 0; c < cells; ++c)
    directions.push_back({0, {Rational(static_cast<long>(rng() % 4)), Rational(static_cast<long>(rng() % 4)), Rational(1)}});
  out.table = std::make_shared<BlockingTable>(out.names, directions, false);
  std::bernoulli_distribution blocks(density);
  std::vector<std::vector<std::pair<size_t, size_t>>> graph(graphs);
  for (auto& g : graph)
    for (size_t p = 0; p < n; ++p)
      for (size_t q = 0; q < n; ++q)
        if (p != q && blocks(rng)) g.push_back({p, q});
  for (size_t c = 0; c < cells; ++c)
    for (auto [p, q] : graph[rng() % graphs]) out.table->add_blocker(p, c, Scope::global, q);
  return out;
}

// Every cell, simplest first (smallest |x| + |y| + |z|, then table order), as the problem orders them.
std::vector<size_t> every_cell_simplest_first(const BlockingTable& t) {
  std::vector<size_t> order(t.cell_count());
  for (size_t c = 0; c < order.size(); ++c) order[c] = c;
  auto size = [&](size_t c) -> Rational { const Vec3& d = t.cells()[c].representative; return abs(d.x) + abs(d.y) + abs(d.z); };
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return size(a) < size(b); });
  return order;
}

bool free_in(const BlockingTable& t, size_t p, size_t c, const Mask& remaining) {
  const PartSet b = t.blockers(p, c, Scope::global);
  for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q))
    if (q != p && remaining.has(q)) return false;
  return true;
}

TEST(CellClasses, OneCellPerGraphGivesWhatEveryCellGives) {
  std::mt19937 rng(38);
  size_t checks = 0, fewer = 0;
  for (int round = 0; round < 30; ++round) {
    const size_t n = 3 + rng() % 9, cells = 20 + rng() % 200, graphs = 1 + rng() % 12;
    const Random r = random_table(rng, n, cells, graphs, 0.6 / static_cast<double>(n) * (1 + rng() % 4));
    Objective o;
    o.kind = ObjectiveKind::costa;
    o.start_tool = "a";
    const std::vector<std::string> tools(n, "a");
    const std::vector<std::array<double, 3>> points(n, {0, 0, 0});
    Problem problem(r.table, Scope::global, Mask(), Mask(), o, tools, points);
    problem.allow_subassemblies(true);
    EXPECT_LE(problem.cell_order().size(), graphs);
    fewer += problem.cell_order().size() < cells;
    const std::vector<size_t> every = every_cell_simplest_first(*r.table);
    Mask remaining = Mask::first_n(n);
    while (remaining) {
      for (size_t p : parts_of(remaining)) {
        std::optional<size_t> expected;
        for (size_t c : every)
          if (free_in(*r.table, p, c, remaining)) {
            expected = c;
            break;
          }
        EXPECT_EQ(problem.first_free_cell(p, remaining), expected) << "part " << p;
        ++checks;
      }
      // The sets that leave together: every cell's reach sets, first cell of each, minimal ones.
      std::vector<StepChoice> sets = problem.subassembly_choices(remaining);
      std::set<std::pair<Mask, size_t>> got;
      for (const StepChoice& s : sets) got.insert({s.moving, s.cell});
      std::vector<Mask> reach;
      std::vector<size_t> found;
      for (size_t c : every)
        for (size_t p : parts_of(remaining)) {
          const Mask m = problem.reach_set(p, c, remaining);
          if (m.count() < 2 || m == remaining || std::find(reach.begin(), reach.end(), m) != reach.end()) continue;
          reach.push_back(m), found.push_back(c);
        }
      std::set<std::pair<Mask, size_t>> expected;
      for (size_t i = 0; i < reach.size(); ++i) {
        bool minimal = true;
        for (size_t j = 0; j < reach.size(); ++j) minimal = minimal && !(j != i && reach[j].subset_of(reach[i]));
        if (minimal) expected.insert({reach[i], found[i]});
      }
      EXPECT_TRUE(got == expected) << got.size() << " sets, " << expected.size() << " over every cell";
      EXPECT_EQ(got.size(), sets.size());
      remaining.erase(parts_of(remaining)[rng() % remaining.count()]);
    }
    o.kind = ObjectiveKind::direction_changes;
    const Problem directions(r.table, Scope::global, Mask(), Mask(), o, tools, points);
    EXPECT_EQ(directions.cell_order(), every) << "the direction is part of the cost: every cell";
  }
  EXPECT_GT(fewer, 20u) << "tables with repeated graphs were drawn";
  std::cout << "[ classes  ] " << checks << " first free cells checked\n";
}

}  // namespace
}  // namespace apart
