// apply_annotations (blocking/blocking_table.h): what a threaded and a fit annotation change in a
// table, cell by cell, against the same assembly's table without them. The peg is drawn
// interfering with its block (a press fit modelled as shared material).
#include "blocking/blocking_table.h"
#include "blocking/table_annotations.h"
#include "blocking/mesh_table.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

Assembly peg_in_block(const std::string& annotation) {
  std::string text =
      "units: mm\nparts:\n  - {name: block, box: [[0, 0, 0], [3, 3, 2]]}\n  - {name: peg, box: [[1, 1, 1], [2, 2, 3]]}\n";
  if (!annotation.empty()) text += "annotations:\n  - " + annotation + "\n";
  return parse_assembly(text, "peg.yaml");
}

constexpr size_t kBlock = 0, kPeg = 1;

size_t cell_along(const BlockingTable& t, const Vec3& d) {
  for (size_t c = 0; c < t.cell_count(); ++c)
    if (t.cells()[c].representative == d) return c;
  ADD_FAILURE() << "no cell along the direction";
  return 0;
}

TEST(Annotations, AThreadedAxisReleasesTheScrewAlongItAndHoldsThePartEverywhere) {
  const BlockingTable plain = build_mesh_table(peg_in_block(""), axis_directions(3));
  const BlockingTable t = build_mesh_table(peg_in_block("{threaded: [peg, block], axis: [0, 0, 1]}"), axis_directions(3));
  const size_t up = cell_along(t, {0, 0, 1});
  EXPECT_NE(plain, t);
  for (Scope s : {Scope::global, Scope::local}) {
    for (size_t c = 0; c < t.cell_count(); ++c) {
      EXPECT_EQ(t.blocks(kBlock, kPeg, c, s), c == up ? false : plain.blocks(kBlock, kPeg, c, s)) << c;
      EXPECT_TRUE(t.blocks(kPeg, kBlock, c, s)) << c;  // the block stays while the screw is in
    }
  }
}

TEST(Annotations, AFitReleasesThePartAlongItsAxisAndTheSeatAgainstIt) {
  const BlockingTable plain = build_mesh_table(peg_in_block(""), axis_directions(3));
  const BlockingTable t = build_mesh_table(peg_in_block("{fit: [peg, block], axis: [0, 0, 1]}"), axis_directions(3));
  const size_t up = cell_along(t, {0, 0, 1}), down = cell_along(t, {0, 0, -1});
  EXPECT_NE(plain, t);
  for (Scope s : {Scope::global, Scope::local}) {
    for (size_t c = 0; c < t.cell_count(); ++c) {
      EXPECT_EQ(t.blocks(kBlock, kPeg, c, s), c != up) << c;    // the peg leaves its seat upwards only
      EXPECT_EQ(t.blocks(kPeg, kBlock, c, s), c != down) << c;  // the same motion, seen from the seat
    }
  }
}

TEST(Annotations, AnAxisNoCellHasIsReported) {
  const Assembly a = peg_in_block("{fit: [peg, block], axis: [1, 1, 0]}");
  const BlockingTable t = build_mesh_table(a, axis_directions(3));
  ASSERT_EQ(axes_without_cells(t, a).size(), 1u);
  for (size_t c = 0; c < t.cell_count(); ++c) EXPECT_TRUE(t.blocks(kBlock, kPeg, c, Scope::global)) << c;
}

TEST(Annotations, AFitNeedsItsAxisAndKnownParts) {
  EXPECT_NE(test::input_error_of([] { peg_in_block("{fit: [peg, block]}"); }).find("needs the axis"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{fit: [peg, lid], axis: [0, 0, 1]}"); }).find("unknown part 'lid'"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{fit: [peg, peg], axis: [0, 0, 1]}"); }).find("fitted into itself"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{fit: [peg, block], threaded: [peg, block], axis: [0, 0, 1]}"); }).find("one of them"),
            std::string::npos);
}

// A clip (the peg here) on its part: the block never blocks it, it blocks the block everywhere;
// the rest of the table is the plain one's.
TEST(Annotations, AClipComesOffWhicheverWayAndHoldsItsPart) {
  const BlockingTable plain = build_mesh_table(peg_in_block(""), axis_directions(3));
  const Assembly a = peg_in_block("clip: [peg, block]");
  ASSERT_EQ(a.annotations.size(), 1u);
  EXPECT_EQ(a.annotations[0].kind, "clip");
  const BlockingTable t = build_mesh_table(a, axis_directions(3));
  size_t free_before = 0;
  for (Scope s : {Scope::global, Scope::local})
    for (size_t c = 0; c < t.cell_count(); ++c) {
      free_before += !plain.blocks(kPeg, kBlock, c, s);
      EXPECT_FALSE(t.blocks(kBlock, kPeg, c, s)) << c;
      EXPECT_TRUE(t.blocks(kPeg, kBlock, c, s)) << c;
    }
  EXPECT_GT(free_before, 0u);  // the geometry let the block go somewhere: the clip holds it
}

TEST(Annotations, AClipNamesTwoPartsAndHasNoAxis) {
  EXPECT_NE(test::input_error_of([] { peg_in_block("{clip: [peg, block], axis: [0, 0, 1]}"); }).find("has no axis"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{clip: [peg]}"); }).find("clip annotation is [clip, part it holds]"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{clip: [peg, peg]}"); }).find("cannot hold itself"), std::string::npos);
  EXPECT_NE(test::input_error_of([] { peg_in_block("{clip: [peg, block], fit: [peg, block]}"); }).find("one of them"), std::string::npos);
}

}  // namespace
}  // namespace apart
