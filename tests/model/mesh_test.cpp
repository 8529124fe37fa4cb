#include "model/mesh.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

TEST(Mesh, BoxMeshIsClosedAndOutward) {
  TriangleMesh box = box_mesh({0, 0, 0}, {2, 3, Rational(1, 2)});
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_EQ(six_signed_volume(box), 6 * 3);  // volume 3
}

TEST(Mesh, TriangulatesNonConvexPlanarFace) {
  // An L-shaped hexagon in the plane z = 1.
  std::vector<Vec3> p = {{0, 0, 1}, {2, 0, 1}, {2, 1, 1}, {1, 1, 1}, {1, 2, 1}, {0, 2, 1}};
  std::vector<std::array<uint32_t, 3>> out;
  ASSERT_TRUE(triangulate_face(p, {0, 1, 2, 3, 4, 5}, out));
  ASSERT_EQ(out.size(), 4u);
  Rational area = 0;  // z-component of the summed cross products: twice the area, counter-clockwise
  for (const auto& t : out) {
    Rational z = cross(p[t[1]] - p[t[0]], p[t[2]] - p[t[0]]).z;
    EXPECT_GT(z, 0) << "every triangle keeps the face orientation";
    area += z;
  }
  EXPECT_EQ(area, 2 * 3);
}

TEST(Mesh, RejectsNonPlanarAndSelfCrossingFaces) {
  std::vector<std::array<uint32_t, 3>> out;
  std::vector<Vec3> skew = {{0, 0, 0}, {1, 0, 0}, {1, 1, 1}, {0, 1, 0}};
  EXPECT_FALSE(triangulate_face(skew, {0, 1, 2, 3}, out));
  std::vector<Vec3> bowtie = {{0, 0, 0}, {1, 1, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_FALSE(triangulate_face(bowtie, {0, 1, 2, 3}, out));
}

TEST(Mesh, WeldMergesExactlyEqualPointsOnly) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {Rational(1) + parse_rational("1e-12"), 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 3, 4}};
  weld_equal_vertices(m);
  EXPECT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.triangles[1][1], m.triangles[0][1]);
  EXPECT_NE(m.triangles[1][2], m.triangles[0][1]);
}

TEST(Mesh, SignedAreaOfPolygon) {
  Polygon2 square{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}};
  EXPECT_EQ(twice_signed_area(square), 8);
  std::reverse(square.vertices.begin(), square.vertices.end());
  EXPECT_EQ(twice_signed_area(square), -8);
}

}  // namespace
}  // namespace apart
