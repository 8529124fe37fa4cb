// The graph layer on shipped datasets and hand-built tables, each expectation derived by hand.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "model/assembly_io.h"
#include "precedence/graphs.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

PartSet set_of(const BlockingTable& t, std::initializer_list<const char*> names) {
  PartSet s(t.part_count());
  for (const char* n : names)
    for (size_t p = 0; p < t.part_count(); ++p)
      if (t.part_names()[p] == n) s.set(p);
  return s;
}

// Box stack: base (fixed), bottom, middle, top, each face-touching the one below.
TEST(Graphs, BoxStackContactGraphHasThreeFaceContactsWithTheirAreas) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  PartGraph g = contact_graph(a, check_assembly(a));
  ASSERT_EQ(g.arcs.size(), 3u);
  EXPECT_FALSE(g.directed);
  std::vector<std::string> labels;
  for (const auto& arc : g.arcs) labels.push_back(g.names[arc.from] + "-" + g.names[arc.to] + " " + arc.label);
  std::sort(labels.begin(), labels.end());
  // Footprints 30 x 30, 20 x 20, 10 x 10 mm: the smaller box of each pair sets the area.
  EXPECT_EQ(labels, (std::vector<std::string>{"base-bottom face 900 mm^2", "bottom-middle face 400 mm^2", "middle-top face 100 mm^2"}));
}

TEST(Graphs, BoxStackUpwardBlockingGraphComponentsAndSeparableSets) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  BlockingTable t = build_mesh_table(a, {{0, 0, 1}});
  PartSet all = all_parts(4);
  // Moving up, each part hits everything above it.
  PartGraph g = directional_blocking_graph(t, 0, all, Scope::global);
  std::vector<std::pair<std::string, std::string>> arcs;
  for (const auto& arc : g.arcs) arcs.push_back({g.names[arc.from], g.names[arc.to]});
  EXPECT_EQ(arcs, (std::vector<std::pair<std::string, std::string>>{
                      {"base", "bottom"}, {"base", "middle"}, {"base", "top"}, {"bottom", "middle"}, {"bottom", "top"}, {"middle", "top"}}));
  EXPECT_EQ(blocking_components(t, 0, all, Scope::global).size(), 4u);
  // Only the top leaves upwards alone; {middle, top} also can, but is not minimal.
  auto sets = separable_subassemblies(t, 0, all, Scope::global);
  ASSERT_EQ(sets.size(), 1u);
  EXPECT_EQ(sets[0], set_of(t, {"top"}));
  // Locally, contacts only: moving up the base touches the bottom alone.
  PartGraph local = directional_blocking_graph(t, 0, all, Scope::local);
  EXPECT_EQ(local.arcs.size(), 3u);
}

// On the six axes the boxes slide sideways freely (four identical empty graphs), and up and down
// give one graph each: three distinct DBGs.
TEST(Graphs, BoxStackNdbgOnTheAxesHasThreeGraphs) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  BlockingTable t = build_mesh_table(a, axis_directions(3));
  auto ndbg = non_directional_blocking_graph(t, Scope::global);
  ASSERT_EQ(ndbg.size(), 3u);
  EXPECT_EQ(ndbg[0].cells, (std::vector<size_t>{0, 1, 2, 3}));
  for (const PartSet& b : ndbg[0].blockers) EXPECT_TRUE(b.none());
  EXPECT_EQ(ndbg[1].cells, (std::vector<size_t>{4}));
  EXPECT_EQ(ndbg[2].cells, (std::vector<size_t>{5}));
}

TEST(Graphs, CyclesMoveTogether) {
  // a and b block each other along d (a sliding pair), c is blocked by nobody.
  BlockingTable t({"a", "b", "c"}, {{0, {1, 0, 0}}}, false);
  t.add_blocker(0, 0, Scope::global, 1);
  t.add_blocker(1, 0, Scope::global, 0);
  PartSet all = all_parts(3);
  auto comps = blocking_components(t, 0, all, Scope::global);
  ASSERT_EQ(comps.size(), 2u);
  EXPECT_EQ(comps[0], set_of(t, {"a", "b"}));
  auto sets = separable_subassemblies(t, 0, all, Scope::global);
  EXPECT_EQ(sets, (std::vector<PartSet>{set_of(t, {"c"}), set_of(t, {"a", "b"})}));
  auto split = two_handed_split(t, all, Scope::global);
  ASSERT_TRUE(split);
  EXPECT_EQ(split->moving, set_of(t, {"c"}));
}

TEST(Graphs, InterlockedThreeHasNoTwoHandedSplit) {
  Assembly a = load_assembly(test::dataset("interlocked-three/assembly.yaml"));
  BlockingTable t = build_cone_table(a, {});
  EXPECT_FALSE(two_handed_split(t, all_parts(a.parts.size()), Scope::global));
}

// Giri 2019's table on the box stack, by hand: along z+ a part is obstructed by every part above
// it, along z- by every part below it; sideways the boxes slide on each other and nothing obstructs.
TEST(Graphs, InterferenceMatrixOfTheBoxStack) {
  Assembly a = load_assembly(test::dataset("box-stack/assembly.yaml"));
  InterferenceMatrix m = interference_matrix(build_mesh_table(a, axis_directions(3)), Scope::global);
  EXPECT_EQ(m.directions, (std::vector<std::string>{"x+", "x-", "y+", "y-", "z+", "z-"}));
  const std::vector<int> up{0, 0, 0, 0, 1, 0}, down{0, 0, 0, 0, 0, 1}, none(6, 0);
  for (size_t p = 0; p < 4; ++p)
    for (size_t q = 0; q < 4; ++q) EXPECT_EQ(m.obstructs[p][q], p == q ? none : q > p ? up : down) << p << " " << q;
}

// Screw through the top plate, threaded into the fixed bottom plate.
TEST(Graphs, SrinivasanAttributesOfTheScrewedPlates) {
  Assembly a = load_assembly(test::dataset("screw-two-plates/assembly.yaml"));
  BlockingTable t = build_mesh_table(a, axis_directions(3));
  PartSet all = all_parts(3);
  SrinivasanAttributes s = srinivasan_attributes(t, all, Scope::global, contact_neighbours(a, check_assembly(a)));
  const size_t bottom = 0, top = 1, screw = 2;
  EXPECT_TRUE(s.disassemblable[screw]);
  EXPECT_FALSE(s.disassemblable[top]);
  EXPECT_FALSE(s.disassemblable[bottom]);
  EXPECT_EQ(s.mating_adjacents[bottom], set_of(t, {"top_plate", "screw"}));
  // The bottom plate is threaded: only the screw's removal frees it.
  EXPECT_EQ(s.removal_influence[bottom], set_of(t, {"screw"}));
  // The top plate leaves up or sideways once the screw is out, or down once the bottom plate is.
  EXPECT_EQ(s.removal_influence[top], set_of(t, {"screw", "bottom_plate"}));
  EXPECT_TRUE(accessibility(t, bottom, screw, Scope::global).empty());  // threaded: AC empty
  PartGraph ri = removal_influence_graph(t, s, all);
  EXPECT_EQ(ri.arcs.size(), 3u);
}

}  // namespace
}  // namespace apart
