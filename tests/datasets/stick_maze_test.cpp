// The stick maze (issue 15 item 6): the verdicts of its two variants, argued from the model and
// checked by both blocking engines.
//
// Why the interlocked variant cannot come apart: a tight peg lets the two sticks it joins move
// apart only along the peg's axis, one sense, so along any direction but that axis each blocks
// the other (a two-way edge of the blocking graph). The pegs are placed so that, for each axis,
// the pegs across it join 17 sticks; so along a direction off every axis all pegs, and along an
// axis the pegs across it, make those 17 one strongly connected component. The loose stick
// x_y2_z1 has one peg, up (+z) into the y stick above it: off the z axis that peg joins it to the
// rest both ways; along -z it rests on the y sticks below (they block it), and the y stick above
// moving down runs into it (it blocks that one); along +z the same, mirrored. So every
// directional blocking graph is strongly connected: no subassembly moves, not even
// infinitesimally (local blocking).
//
// Why the separable variant comes apart, and only along x: without that peg the loose stick's
// contacts are faces parallel to x (y sticks above and below, z sticks on both sides), so along
// +-x nothing blocks it, and its cells past the lattice touch nothing; along any direction with
// a y or z component a neighbour blocks it and another runs into it, and the other 17 stay one
// component as above.
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/separation.h"
#include "datasets/families.h"
#include "geometry/check_assembly.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

bool along_x(const Vec3& d) { return d.y == 0 && d.z == 0; }

void expect_interlocked(const BlockingTable& table, const std::string& what, std::vector<Scope> scopes = {Scope::local, Scope::global}) {
  const PartSet all = all_parts(table.part_count());
  for (size_t c = 0; c < table.cell_count(); ++c)
    for (Scope scope : scopes)
      EXPECT_FALSE(separating_subassembly(table, c, all, scope)) << what << ": moves along " << table.cells()[c].representative;
}

void expect_only_the_loose_stick_along_x(const BlockingTable& table, const std::string& what) {
  const PartSet all = all_parts(table.part_count());
  const size_t loose = datasets::stick_maze_loose_stick();
  size_t x_cells = 0;
  for (size_t c = 0; c < table.cell_count(); ++c) {
    const Vec3& d = table.cells()[c].representative;
    for (Scope scope : {Scope::local, Scope::global}) {
      const bool moves = separating_subassembly(table, c, all, scope).has_value();
      EXPECT_EQ(moves, along_x(d)) << what << ": along " << d;
    }
    std::vector<size_t> free = table.removable(loose, all);
    const bool loose_free = std::find(free.begin(), free.end(), c) != free.end();
    EXPECT_EQ(loose_free, along_x(d)) << what << ": the loose stick along " << d;
    x_cells += along_x(d);
  }
  EXPECT_EQ(x_cells, 2u) << what;  // +x and -x are cells of their own
}

TEST(StickMaze, EighteenSticksTouchingNotOverlapping) {
  for (bool interlocked : {true, false}) {
    Assembly a = datasets::stick_maze(4, interlocked);
    ASSERT_EQ(a.parts.size(), 18u);
    AssemblyCheck check = check_assembly(a);
    EXPECT_TRUE(check.overlaps.empty()) << a.source;
    EXPECT_TRUE(check.valid()) << a.source;
  }
  EXPECT_EQ(datasets::stick_maze(4, true).parts[datasets::stick_maze_loose_stick()].name, "x_y2_z1");
}

TEST(StickMaze, TheVariantsDifferInOnePeg) {
  for (int sides : {4, 8, 32}) {
    Assembly locked = datasets::stick_maze(sides, true), loose = datasets::stick_maze(sides, false);
    const size_t s = datasets::stick_maze_loose_stick();
    size_t differing = 0;
    for (size_t p = 0; p < 18; ++p)
      if (!(locked.parts[p].solids == loose.parts[p].solids)) ++differing;
    // The loose stick's peg and the hole in the y stick above it.
    EXPECT_EQ(differing, 2u) << sides;
    ASSERT_EQ(locked.parts[s].solids.size(), loose.parts[s].solids.size() + 1) << sides;
    EXPECT_EQ(locked.parts[s].solids.back().vertices.size(), 2u * sides) << sides;
    std::vector<TriangleMesh> kept(locked.parts[s].solids.begin(), locked.parts[s].solids.end() - 1);
    EXPECT_EQ(kept, loose.parts[s].solids) << sides;
  }
}

TEST(StickMaze, InterlockedInEveryCellByBothEngines) {
  Assembly a = datasets::stick_maze(4, true);
  expect_interlocked(build_cone_table(a, {}), "cone engine, continuous cells");
  expect_interlocked(build_mesh_table(a, cube_directions(3)), "mesh engine, 26 directions");
}

TEST(StickMaze, SeparableOnlyByTheLooseStickAlongXByBothEngines) {
  Assembly a = datasets::stick_maze(4, false);
  expect_only_the_loose_stick_along_x(build_cone_table(a, {}), "cone engine, continuous cells");
  expect_only_the_loose_stick_along_x(build_mesh_table(a, cube_directions(3)), "mesh engine, 26 directions");
}

TEST(StickMaze, OctagonalPegsGiveTheSameVerdicts) {
  expect_interlocked(build_cone_table(datasets::stick_maze(8, true), {}), "8-gon pegs, interlocked");
  expect_only_the_loose_stick_along_x(build_cone_table(datasets::stick_maze(8, false), {}), "8-gon pegs, separable");
  expect_interlocked(build_mesh_table(datasets::stick_maze(8, true), cube_directions(3)), "8-gon pegs, mesh engine");
}

// Issue 33: SGAL's pegs (regular n-gons as 15-digit decimals, loose in their holes) put the
// pieces' planes in general position. A loose peg touches nothing, so locally every stick slides
// along its own axis; globally a peg in a blind hole still blocks every direction but out of it,
// and the argument above holds: interlocked (the continuous cells' verdict, against the mesh
// engine at sampled cells: ContinuousAgrees.StickMazeWithLooseDecimalPegs).
TEST(StickMaze, LooseDecimalPegsTouchNothingAndTheMeshEngineFindsThemInterlocked) {
  Assembly a = datasets::stick_maze(4, true, datasets::PegFit::loose_decimal);
  AssemblyCheck check = check_assembly(a);
  EXPECT_TRUE(check.valid()) << a.source;
  // The same sticks touch as with tight pegs, by their faces only (a loose peg touches nothing).
  AssemblyCheck tight = check_assembly(datasets::stick_maze(4, true));
  EXPECT_EQ(check.contacts.size(), tight.contacts.size());
  expect_interlocked(build_mesh_table(a, cube_directions(3)), "4-gon loose decimal pegs, mesh engine", {Scope::global});
}

}  // namespace
}  // namespace apart
