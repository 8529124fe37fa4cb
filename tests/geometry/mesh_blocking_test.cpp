// The mesh engine's rule on the cases that decide it: face, edge and point contacts, sliding
// contacts, gaps, non-convex parts and several solids.
#include "geometry/mesh_blocking.h"

#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

Assembly boxes(const std::string& moving) {
  return load_assembly(test::write_file("b.yaml", "units: mm\nparts:\n  - name: fixed\n    box: [[0, 0, 0], [2, 2, 2]]\n"
                                                  "  - name: moving\n    " + moving + "\n"));
}

struct Expect {
  Vec3 d;
  bool global, local;
};

void check(const Assembly& a, const std::vector<Expect>& cases) {
  for (const Expect& e : cases) {
    DirectionProjection projection(a, e.d);
    EXPECT_EQ(projection.blocks(0, 1), e.global) << to_string(e.d);
    EXPECT_EQ(projection.blocks_locally(0, 1), e.local) << to_string(e.d);
  }
}

TEST(MeshBlocking, FaceContact) {
  check(boxes("box: [[0, 0, 2], [1, 1, 3]]"), {{{0, 0, -1}, true, true},
                                                {{1, 1, -1}, true, true},
                                                {{1, 0, 0}, false, false},   // sliding on the contact face
                                                {{0, 0, 1}, false, false},
                                                {{1, 0, 1}, false, false}});
}

TEST(MeshBlocking, GapBlocksGloballyOnly) {
  check(boxes("box: [[0, 0, 3], [1, 1, 4]]"), {{{0, 0, -1}, true, false},
                                                {{1, 0, -1}, true, false},    // still lands on the box
                                                {{3, 0, -1}, false, false},   // passes beside it
                                                {{2, 0, -1}, false, false}}); // grazes its edge only
}

TEST(MeshBlocking, EdgeAndPointContacts) {
  check(boxes("box: [[2, 2, 0], [3, 3, 2]]"), {{{-1, -1, 0}, true, true},
                                                {{-1, 0, 0}, false, false},  // slides along the y = 2 plane
                                                {{-2, -1, 1}, true, true}});
  check(boxes("box: [[2, 2, 2], [3, 3, 3]]"), {{{-1, -1, -1}, true, true},
                                                {{-1, -1, 0}, false, false},
                                                {{-1, 0, 0}, false, false}});
}

TEST(MeshBlocking, NonConvexObstacleAndSeveralSolids) {
  // The moving box sits inside a U made of three solids: free only upwards.
  Assembly a = load_assembly(test::write_file("u.yaml", R"(units: mm
parts:
  - name: u
    solids: [{box: [[0, 0, 0], [3, 1, 1]]}, {box: [[0, 1, 0], [1, 3, 1]]}, {box: [[2, 1, 0], [3, 3, 1]]}]
  - name: peg
    box: [[1, 1, 0], [2, 2, 1]]
)"));
  check(a, {{{0, 1, 0}, false, false},  // out through the open side
            {{0, -1, 0}, true, true},
            {{1, 0, 0}, true, true},
            {{-1, 1, 0}, true, true},
            {{0, 0, 1}, false, false},
            {{0, 1, 1}, false, false}});
}

TEST(MeshBlocking, TwoDimensions) {
  Assembly a = load_assembly(test::write_file("flat.yaml", R"(units: mm
dimension: 2
parts:
  - name: floor
    rectangle: [[0, 0], [4, 1]]
  - name: block
    rectangle: [[1, 1], [2, 2]]
)"));
  check(a, {{{0, -1, 0}, true, true}, {{1, 0, 0}, false, false}, {{0, 1, 0}, false, false}, {{1, -1, 0}, true, true}});
}

}  // namespace
}  // namespace apart
