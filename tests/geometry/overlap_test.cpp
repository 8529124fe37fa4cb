// The exact overlap volume of two solids: corefinement, and Nef polyhedra where corefinement
// refuses (a non-manifold intersection, as touching real CAD gives). Both against each other and
// against the volumes of box intersections computed by hand.
#include "geometry/blocking_cone.h"
#include "geometry/check_assembly.h"
#include "geometry/internal/solid_checks.h"

#include "model/assembly_io.h"
#include "model/mesh.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <random>
#include <sstream>

namespace apart {
namespace {

// An inline mesh of the prism over a counter-clockwise outline (unit cells), height 1.
std::string prism_yaml(const std::vector<std::pair<int, int>>& outline) {
  std::ostringstream y;
  const size_t n = outline.size();
  y << "{vertices: [";
  for (int z : {0, 1})
    for (const auto& [x, yy] : outline) y << "[" << x << ", " << yy << ", " << z << "], ";
  y << "], faces: [[";
  for (size_t k = n; k-- > 0;) y << k << (k ? ", " : "");  // the bottom, facing down
  y << "], [";
  for (size_t k = 0; k < n; ++k) y << n + k << (k + 1 < n ? ", " : "");
  y << "]";
  for (size_t k = 0; k < n; ++k) y << ", [" << k << ", " << (k + 1) % n << ", " << n + (k + 1) % n << ", " << n + k << "]";
  y << "]}";
  return y.str();
}

Assembly l_prisms() {
  // a covers the unit cells (0,0), (1,0), (1,1); b covers (0,0), (0,1), (1,1). Both are sound
  // L-shaped solids; their intersection is the cells (0,0) and (1,1), two cubes that meet only
  // along the vertical edge x = y = 1: not a manifold, so corefinement cannot build it.
  return load_assembly(test::write_file("l-prisms.yaml", "units: mm\nparts:\n  - name: a\n    mesh: " +
                                                             prism_yaml({{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}) +
                                                             "\n  - name: b\n    mesh: " +
                                                             prism_yaml({{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {0, 2}}) + "\n"));
}

TEST(Overlap, NonManifoldIntersectionIsDecidedByNefPolyhedra) {
  Assembly a = l_prisms();
  const TriangleMesh &ma = a.parts[0].placed_solids[0], &mb = a.parts[1].placed_solids[0];
  EXPECT_EQ(internal::overlap_volume_nef(ma, mb).volume, Rational(2));
  EXPECT_FALSE(internal::overlap_volume_corefined(ma, mb).has_value());  // corefinement refuses
  EXPECT_EQ(internal::overlap_volume(ma, mb).volume, Rational(2));        // and the fallback answers
  AssemblyCheck check = check_assembly(a);
  ASSERT_EQ(check.overlaps.size(), 1u);
  EXPECT_EQ(check.overlaps[0].measure, Rational(2));
}

TEST(Overlap, SolidsTouchingAlongAnEdgeOrAFaceDoNotOverlap) {
  // The same outlines one unit apart in z (face contact) and shifted to share only an edge.
  for (const std::string& b : {"{vertices: [[0,0,1],[2,0,1],[2,2,1],[0,2,1],[0,0,2],[2,0,2],[2,2,2],[0,2,2]], "
                               "faces: [[3,2,1,0],[4,5,6,7],[0,1,5,4],[1,2,6,5],[2,3,7,6],[3,0,4,7]]}",
                               "{vertices: [[2,2,0],[3,2,0],[3,3,0],[2,3,0],[2,2,1],[3,2,1],[3,3,1],[2,3,1]], "
                               "faces: [[3,2,1,0],[4,5,6,7],[0,1,5,4],[1,2,6,5],[2,3,7,6],[3,0,4,7]]}"}) {
    Assembly a = load_assembly(test::write_file("touch.yaml", "units: mm\nparts:\n  - name: a\n    mesh: " +
                                                                   prism_yaml({{0, 0}, {2, 0}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}) +
                                                                   "\n  - name: b\n    mesh: " + b + "\n"));
    EXPECT_EQ(internal::overlap_volume_nef(a.parts[0].placed_solids[0], a.parts[1].placed_solids[0]).volume, Rational(0)) << b;
    EXPECT_TRUE(check_assembly(a).overlaps.empty()) << b;
  }
}

// Random boxes on a coarse grid (so that faces, edges and corners often coincide): the Nef volume,
// the corefinement volume and the product of the overlapping extents agree exactly.
TEST(Overlap, NefAndCorefinementAgreeWithBoxArithmetic) {
  std::mt19937 rng(1500);
  size_t positive = 0;
  std::uniform_int_distribution<int> coord(0, 2), size(1, 3);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<std::pair<Vec3, Vec3>> boxes;
    for (int b = 0; b < 2; ++b) {
      Vec3 low{coord(rng), coord(rng), coord(rng)};
      boxes.push_back({low, low + Vec3{size(rng), size(rng), size(rng)}});
    }
    Rational expected = 1;
    for (int k = 0; k < 3; ++k) {
      Rational low = std::max(boxes[0].first[k], boxes[1].first[k]), high = std::min(boxes[0].second[k], boxes[1].second[k]);
      expected *= high > low ? high - low : Rational(0);
    }
    const TriangleMesh ma = box_mesh(boxes[0].first, boxes[0].second), mb = box_mesh(boxes[1].first, boxes[1].second);
    EXPECT_EQ(internal::overlap_volume_nef(ma, mb).volume, expected) << trial;
    auto corefined = internal::overlap_volume_corefined(ma, mb);
    ASSERT_TRUE(corefined.has_value()) << trial;  // boxes intersect in a box: a manifold
    EXPECT_EQ(corefined->volume, expected) << trial;
    positive += expected > 0;
  }
  EXPECT_GT(positive, 10u);
}

// The separating face plane (geometry/separating_plane.cpp) is a shortcut before corefinement:
// where it says "separated", corefinement must find no volume; on touching and apart boxes it
// must say so (the case it is there for); on interpenetrating solids never; and past its integer
// range it says nothing. Random convex hulls of 4-8 points, on integers and on thirds.
TEST(Overlap, AFacePlaneSeparatesOnlyWhatCorefinementFindsApart) {
  std::mt19937 rng(3700);
  std::uniform_int_distribution<int> coord(0, 6);
  size_t separated = 0, overlapping = 0, touching_boxes = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const Rational unit = trial % 2 ? Rational(1) : Rational(1, 3);
    auto hull = [&] {
      std::vector<Vec3> points;
      const int n = 4 + static_cast<int>(rng() % 5);
      for (int k = 0; k < n; ++k) points.push_back(unit * Vec3{coord(rng), coord(rng), coord(rng)});
      return convex_hull_mesh(points);
    };
    const TriangleMesh a = hull(), b = hull();
    if (a.triangles.empty() || b.triangles.empty()) continue;  // flat: no solid
    auto corefined = internal::overlap_volume_corefined(a, b);
    const Rational volume = corefined ? corefined->volume : internal::overlap_volume_nef(a, b).volume;
    const bool apart = internal::separated_by_a_face_plane(a, b);
    if (apart) EXPECT_EQ(volume, 0) << trial;
    separated += apart, overlapping += volume > 0;
  }
  EXPECT_GT(separated, 10u);
  EXPECT_GT(overlapping, 10u);
  for (int trial = 0; trial < 40; ++trial) {  // boxes side by side, on a face, an edge or a corner
    const Vec3 low{coord(rng), coord(rng), coord(rng)};
    const Vec3 high = low + Vec3{1 + coord(rng), 1 + coord(rng), 1 + coord(rng)};
    Vec3 shift{0, 0, 0};
    shift[trial % 3] = high[trial % 3] - low[trial % 3];
    if (trial % 2) shift[(trial + 1) % 3] = high[(trial + 1) % 3] - low[(trial + 1) % 3];
    const TriangleMesh a = box_mesh(low, high), b = box_mesh(low + shift, high + shift);
    EXPECT_TRUE(internal::separated_by_a_face_plane(a, b)) << trial;
    EXPECT_EQ(internal::overlap_volume(a, b).volume, 0) << trial;
    ++touching_boxes;
  }
  EXPECT_EQ(touching_boxes, 40u);
  const Rational huge = Rational(mpz_class(1) << 41);  // past the 128-bit products: not shown, not wrong
  EXPECT_FALSE(internal::separated_by_a_face_plane(box_mesh({0, 0, 0}, {huge, 1, 1}), box_mesh({huge, 0, 0}, {huge + 1, 1, 1})));
  EXPECT_TRUE(internal::separated_by_a_face_plane(box_mesh({0, 0, 0}, {1, 1, 1}), box_mesh({1, 0, 0}, {2, 1, 1})));
}

}  // namespace
}  // namespace apart
