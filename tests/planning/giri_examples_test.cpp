// Giri 2019 golden tests on our reconstruction of its examples (datasets/giri2019-*): the
// double-acting cylinder's contact graph (7 parts, 12 edges) and Table 2's six sequences, each
// operation checked exactly and each reached by a chromosome the GA rates feasible (fitness TC1).
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "model/assembly_io.h"
#include "pipeline/assembly_problem.h"
#include "planning/edge_cut_decoder.h"
#include "precedence/graphs.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <bit>
#include <sstream>

namespace apart {
namespace {

Problem cylinder(bool subassemblies = true) {
  Assembly a = load_assembly(test::dataset("giri2019-cylinder/assembly.yaml"));
  auto table = std::make_shared<const BlockingTable>(build_cone_table(a, axis_directions(3)));
  ProblemOptions o;
  o.subassemblies = subassemblies;
  return make_problem(a, table, o);
}

Mask parts(const Problem& p, const std::string& list) {  // "p1 p2"
  std::istringstream in(list);
  Mask m;
  for (std::string name; in >> name;) {
    auto it = std::find(p.part_names().begin(), p.part_names().end(), name);
    EXPECT_NE(it, p.part_names().end()) << name;
    m.insert(static_cast<size_t>(it - p.part_names().begin()));
  }
  return m;
}

// One operation of Table 2: `moving` leaves `from` (a subassembly present at that point).
struct Split {
  std::string moving, from;
};

// Table 2 of the paper in our notation: "Sa4,3 & Sa1,2" is the split of {1, 2, 3, 4} into {3, 4}
// and {1, 2}; "P4,3" the division of {3, 4}; a part leaving the main assembly leaves all that is
// left of it. Which side of a split moves the paper does not say; we name one that can.
const std::vector<std::vector<Split>> kTable2 = {
    // 1. p2 -> p1 -> p4 -> p3 -> p7 -> p6 -> p5
    {{"p2", "p1 p2 p3 p4 p5 p6 p7"}, {"p1", "p1 p3 p4 p5 p6 p7"}, {"p4", "p3 p4 p5 p6 p7"}, {"p3", "p3 p5 p6 p7"},
     {"p7", "p5 p6 p7"}, {"p6", "p5 p6"}},
    // 2. P7 -> p6 -> p5 -> Sa4,3 & Sa1,2 -> P4,3 -> P1,2
    {{"p7", "p1 p2 p3 p4 p5 p6 p7"}, {"p6", "p1 p2 p3 p4 p5 p6"}, {"p5", "p1 p2 p3 p4 p5"}, {"p3 p4", "p1 p2 p3 p4"},
     {"p4", "p3 p4"}, {"p2", "p1 p2"}},
    // 3. P7 -> p6 -> p5 -> Sa1,2 & Sa4,3 -> P1,2 -> P4,3
    {{"p7", "p1 p2 p3 p4 p5 p6 p7"}, {"p6", "p1 p2 p3 p4 p5 p6"}, {"p5", "p1 p2 p3 p4 p5"}, {"p1 p2", "p1 p2 p3 p4"},
     {"p2", "p1 p2"}, {"p4", "p3 p4"}},
    // 4. Sa1,2 & Sa4,3,7,6,5 -> P4 -> P3 -> P7 -> P6 -> P5 -> P1,2
    {{"p1 p2", "p1 p2 p3 p4 p5 p6 p7"}, {"p4", "p3 p4 p5 p6 p7"}, {"p3", "p3 p5 p6 p7"}, {"p7", "p5 p6 p7"},
     {"p6", "p5 p6"}, {"p2", "p1 p2"}},
    // 5. p2 -> Sa3,4 & Sa1,5,6,7 -> p3,4 -> p1 -> p7 -> p6 -> p5
    {{"p2", "p1 p2 p3 p4 p5 p6 p7"}, {"p3 p4", "p1 p3 p4 p5 p6 p7"}, {"p4", "p3 p4"}, {"p1", "p1 p5 p6 p7"},
     {"p7", "p5 p6 p7"}, {"p6", "p5 p6"}},
    // 6. p2 -> Sa3,4 & Sa1,5,6,7 -> p1 -> p7 -> p6 -> p5 -> p3,4
    {{"p2", "p1 p2 p3 p4 p5 p6 p7"}, {"p3 p4", "p1 p3 p4 p5 p6 p7"}, {"p1", "p1 p5 p6 p7"}, {"p7", "p5 p6 p7"},
     {"p6", "p5 p6"}, {"p4", "p3 p4"}},
};

TEST(GiriExamples, CylinderContactGraphHasTwelveEdges) {
  Problem p = cylinder();
  std::vector<ContactEdge> edges = contact_edges(p);
  std::string text;
  for (auto [a, b] : edges) text += p.part_names()[a] + "-" + p.part_names()[b] + " ";
  EXPECT_EQ(text, "p1-p2 p1-p4 p1-p5 p2-p3 p2-p4 p3-p4 p3-p5 p3-p6 p3-p7 p5-p6 p5-p7 p6-p7 ");
}

TEST(GiriExamples, CylinderTable2SequencesAreLegalOperationByOperation) {
  Problem p = cylinder();
  for (size_t s = 0; s < kTable2.size(); ++s)
    for (const Split& op : kTable2[s])
      EXPECT_TRUE(separating_cell(p, parts(p, op.moving), parts(p, op.from))) << "sequence " << s + 1 << ": " << op.moving << " from " << op.from;
  // The rod is free along -z by geometry, but screwed to the piston (the paper's rule 2 case):
  // it cannot leave the whole assembly, nor the piston before it is unscrewed.
  EXPECT_FALSE(separating_cell(p, parts(p, "p3"), p.all()));
  EXPECT_FALSE(separating_cell(p, parts(p, "p3"), parts(p, "p3 p4")));
}

// A chromosome for a sequence: each operation's crossing edges in turn. Decoding it gives the
// same operations, all legal: fitness TC1 (no penalty), the value the GA rates feasible.
TEST(GiriExamples, Table2SequencesAreFeasibleChromosomes) {
  Problem p = cylinder();
  std::vector<ContactEdge> edges = contact_edges(p);
  for (size_t s = 0; s < kTable2.size(); ++s) {
    std::vector<size_t> chromosome;
    std::vector<bool> used(edges.size(), false);
    for (const Split& op : kTable2[s]) {
      Mask moving = parts(p, op.moving), rest = parts(p, op.from) - moving;
      for (size_t e = 0; e < edges.size(); ++e) {
        Mask a = part_bit(edges[e].first), b = part_bit(edges[e].second);
        if (!used[e] && (((a & moving) && (b & rest)) || ((b & moving) && (a & rest)))) chromosome.push_back(e), used[e] = true;
      }
    }
    ASSERT_EQ(chromosome.size(), edges.size()) << "sequence " << s + 1;
    DecodedChromosome d = decode_chromosome(p, edges, chromosome, GiriWeights{});
    EXPECT_EQ(d.violations, 0u) << "sequence " << s + 1 << ": " << operations_text(p, d);
    EXPECT_EQ(d.fitness(), 12 * 20) << "sequence " << s + 1;
    ASSERT_EQ(d.operations.size(), kTable2[s].size()) << operations_text(p, d);
    for (size_t k = 0; k < d.operations.size(); ++k) {
      const CutOperation& op = d.operations[k];
      Mask moving = parts(p, kTable2[s][k].moving), from = parts(p, kTable2[s][k].from);
      EXPECT_EQ(op.from, from) << "sequence " << s + 1 << " operation " << k + 1;
      EXPECT_TRUE(op.moving == moving || op.moving == (from - moving)) << "sequence " << s + 1 << " operation " << k + 1;
    }
  }
}

// Table 1: the interference matrix of part 5 (the gib) of the strap-type connecting-rod end,
// along x+ x- y+ y- z+ z-, from exact blocking.
TEST(GiriExamples, ConnectingRodTable1) {
  Assembly a = load_assembly(test::dataset("giri2019-connecting-rod/assembly.yaml"));
  BlockingTable table = build_cone_table(a, axis_directions(3));
  InterferenceMatrix m = interference_matrix(table, Scope::global);
  EXPECT_EQ(m.directions, (std::vector<std::string>{"x+", "x-", "y+", "y-", "z+", "z-"}));
  const std::vector<std::vector<int>> table1 = {
      {1, 1, 1, 1, 1, 1},  // p1
      {1, 1, 1, 1, 1, 1},  // p2
      {0, 1, 0, 0, 0, 0},  // p3
      {0, 1, 0, 0, 0, 0},  // p4
      {1, 0, 1, 0, 0, 0},  // p6
      {1, 0, 0, 0, 0, 0},  // p7
      {1, 0, 0, 0, 0, 0},  // p8
  };
  std::vector<std::vector<int>> ours;
  for (size_t other = 0; other < 8; ++other)
    if (other != 4) ours.push_back(m.obstructs[4][other]);
  EXPECT_EQ(ours, table1);
  // Held in all six directions by p1 and p2: no single translation takes the gib out, which is
  // why the paper needs its rule 4 (two moves).
  std::vector<size_t> free = table.removable(4, all_parts(8), Scope::global);
  EXPECT_TRUE(free.empty());
}

}  // namespace
}  // namespace apart
