// Merging a part's convex pieces whose union is convex (geometry/merge_convex_pieces.h): which
// pairs merge, that the part stays the same point set, and (blocking/cone_table_test.cpp) that the
// cone engine's graphs do not change.
#include "geometry/merge_convex_pieces.h"
#include "geometry/convex_pieces.h"

#include "datasets/random_cells.h"
#include "geometry/blocking_cone.h"
#include "model/assembly_io.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace apart {
namespace {

ConvexPiece box(const Vec3& lo, const Vec3& hi) { return {box_mesh(lo, hi).vertices}; }

Rational six_volume(const ConvexPiece& p) { return six_signed_volume(convex_hull_mesh(p.vertices)); }
Rational six_volume(const std::vector<ConvexPiece>& pieces) {
  Rational v = 0;
  for (const ConvexPiece& p : pieces) v += six_volume(p);
  return v;
}

std::set<std::string> vertex_set(const ConvexPiece& p) {
  std::set<std::string> out;
  for (const Vec3& v : p.vertices) out.insert(to_string(v));
  return out;
}

// Same volume and no two pieces overlapping: the merged pieces are the part's point set again.
void expect_same_solid(const std::vector<ConvexPiece>& before, const std::vector<ConvexPiece>& after, const std::string& what) {
  EXPECT_EQ(six_volume(after), six_volume(before)) << what;
  for (size_t i = 0; i < after.size(); ++i)
    for (size_t j = i + 1; j < after.size(); ++j)
      EXPECT_NE(blocking_cone_3(after[i], after[j]).relation, PieceRelation::overlapping) << what << ": pieces " << i << ", " << j;
}

TEST(MergeConvexPieces, ARowOfCubesIsOneBox) {
  std::vector<ConvexPiece> row;
  for (int k = 0; k < 6; ++k) row.push_back(box({k, 0, 0}, {k + 1, 1, 1}));
  std::swap(row[1], row[4]);  // out of order: the grown piece meets the ones it skipped
  const std::vector<ConvexPiece> merged = merge_convex_pieces(row, 3);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(vertex_set(merged[0]), vertex_set(box({0, 0, 0}, {6, 1, 1})));
}

TEST(MergeConvexPieces, ABoxCutAlongADiagonalIsTheBoxAgain) {
  // Two triangular prisms: [0,2] x [0,1] x [0,1] cut by the plane x = 2y.
  const ConvexPiece lower{{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 0, 1}, {2, 0, 1}, {2, 1, 1}}};
  const ConvexPiece upper{{{0, 0, 0}, {2, 1, 0}, {0, 1, 0}, {0, 0, 1}, {2, 1, 1}, {0, 1, 1}}};
  const std::vector<ConvexPiece> merged = merge_convex_pieces({lower, upper}, 3);
  ASSERT_EQ(merged.size(), 1u);
  EXPECT_EQ(vertex_set(merged[0]), vertex_set(box({0, 0, 0}, {2, 1, 1})));
}

TEST(MergeConvexPieces, PiecesWhoseUnionIsNotConvexStayApart) {
  // An L of three cubes: the corner cube merges with one arm, the other arm stays.
  const std::vector<ConvexPiece> ell{box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 1, 1}), box({0, 1, 0}, {1, 2, 1})};
  const std::vector<ConvexPiece> merged = merge_convex_pieces(ell, 3);
  EXPECT_EQ(merged.size(), 2u);
  expect_same_solid(ell, merged, "L");
  // A face contact that is not a whole common facet, an edge contact, a gap: none merges.
  EXPECT_EQ(merge_convex_pieces({box({0, 0, 0}, {1, 1, 1}), box({1, 0, 0}, {2, 2, 1})}, 3).size(), 2u);
  EXPECT_EQ(merge_convex_pieces({box({0, 0, 0}, {1, 1, 1}), box({1, 1, 0}, {2, 2, 1})}, 3).size(), 2u);
  EXPECT_EQ(merge_convex_pieces({box({0, 0, 0}, {1, 1, 1}), box({2, 0, 0}, {3, 1, 1})}, 3).size(), 2u);
  // Overlapping pieces are left as given even where their union is convex (the volumes would
  // not tell a convex union from an overlap that fills a dent).
  EXPECT_EQ(merge_convex_pieces({box({0, 0, 0}, {2, 1, 1}), box({1, 0, 0}, {3, 1, 1})}, 3).size(), 2u);
  // 2D pieces are not merged.
  EXPECT_EQ(merge_convex_pieces({{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}}, {{{0, 0, 0}, {1, 1, 0}, {0, 1, 0}}}}, 2).size(), 2u);
}

// Random assemblies are cells of random plane arrangements dealt out to parts: two cells on either
// side of one plane have a convex union, so parts merge often; rotated ones have large rationals.
TEST(MergeConvexPieces, RandomPartsKeepTheirVolumeAndMerge) {
  std::mt19937 rng(3);
  size_t before = 0, after = 0;
  for (int k = 0; k < 30; ++k) {
    const Assembly a = datasets::random_assembly(rng, {6 + k % 5, 1 + k % 3, k % 3 == 0, k % 4 == 1});
    for (const Part& part : a.parts) {
      std::vector<ConvexPiece> pieces;
      for (const TriangleMesh& m : part.placed_solids) pieces.push_back({m.vertices});
      const std::vector<ConvexPiece> merged = merge_convex_pieces(pieces, 3);
      expect_same_solid(pieces, merged, a.source + " " + part.name);
      before += pieces.size(), after += merged.size();
    }
  }
  EXPECT_LT(after, before);
  std::cout << "[ pieces   ] 30 random assemblies: " << before << " pieces, " << after << " after merging\n";
}

TEST(MergeConvexPieces, CgalsDecompositionOfAPrismWithANotch) {
  // A U prism (outline extruded): CGAL's Nef decomposition cuts it at its reflex edges.
  Assembly a = load_assembly(test::write_file("u.yaml", R"(units: mm
parts:
  - name: u
    mesh: {vertices: [[0,0,0],[3,0,0],[3,2,0],[2,2,0],[2,1,0],[1,1,0],[1,2,0],[0,2,0],
                      [0,0,1],[3,0,1],[3,2,1],[2,2,1],[2,1,1],[1,1,1],[1,2,1],[0,2,1]],
           faces: [[0,7,6,5,4,3,2,1],[8,9,10,11,12,13,14,15],[0,1,9,8],[1,2,10,9],[2,3,11,10],[3,4,12,11],[4,5,13,12],
                   [5,6,14,13],[6,7,15,14],[7,0,8,15]]}
)"));
  const std::vector<ConvexPiece> pieces = decompose_solid(a.parts[0].placed_solids[0]);
  const std::vector<ConvexPiece> merged = merge_convex_pieces(pieces, 3);
  expect_same_solid(pieces, merged, "U");
  EXPECT_EQ(six_volume(merged), 6 * 5);
  EXPECT_LE(merged.size(), pieces.size());
  EXPECT_GE(merged.size(), 3u);  // a U needs three convex pieces
  std::cout << "[ pieces   ] U prism: " << pieces.size() << " from the decomposition, " << merged.size() << " merged\n";
}

// Issue 34: a hollow shell (a box with a box-shaped cavity) decomposes into pieces of the walls
// only: their volume is the shell's (outer minus cavity), and none holds the cavity's centre, where
// a ball can sit without overlapping it (it was refused as overlapping: the cavity was filled).
TEST(ConvexPieces, AHollowShellsCavityIsNoMaterial) {
  TriangleMesh outer = box_mesh({0, 0, 0}, {10, 10, 10}), cavity = box_mesh({2, 2, 2}, {8, 8, 8});
  TriangleMesh shell = outer;
  const auto offset = static_cast<uint32_t>(shell.vertices.size());
  shell.vertices.insert(shell.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
  for (const auto& t : cavity.triangles) shell.triangles.push_back({t[0] + offset, t[2] + offset, t[1] + offset});  // facing into the cavity
  ASSERT_EQ(six_signed_volume(shell), 6 * (1000 - 216));
  const std::vector<ConvexPiece> pieces = decompose_solid(shell);
  EXPECT_EQ(six_volume(pieces), 6 * (1000 - 216));
  for (const ConvexPiece& p : pieces) {
    const TriangleMesh hull = convex_hull_mesh(p.vertices);
    bool holds_centre = true;
    for (const auto& t : hull.triangles)
      if (dot(cross(hull.vertices[t[1]] - hull.vertices[t[0]], hull.vertices[t[2]] - hull.vertices[t[0]]), Vec3{5, 5, 5} - hull.vertices[t[0]]) >= 0)
        holds_centre = false;
    EXPECT_FALSE(holds_centre) << "a piece fills the cavity";
  }
}

}  // namespace
}  // namespace apart
