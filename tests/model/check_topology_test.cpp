#include "model/check_topology.h"

#include "support/test_support.h"

#include <gtest/gtest.h>

namespace apart {
namespace {

using test::tetrahedron;

std::vector<Defect> defects_of(const TriangleMesh& m) {
  std::vector<Defect> out;
  for (const Finding& f : check_mesh_topology(m)) out.push_back(f.defect);
  return out;
}

TEST(CheckTopology, SoundTetrahedronHasNoDefects) { EXPECT_TRUE(check_mesh_topology(tetrahedron()).empty()); }

TEST(CheckTopology, OpenMesh) {
  TriangleMesh m = tetrahedron();
  m.triangles.pop_back();
  EXPECT_EQ(defects_of(m), std::vector<Defect>{Defect::open_boundary});
  EXPECT_NE(check_mesh_topology(m).front().detail.find("3 boundary edges"), std::string::npos);
}

TEST(CheckTopology, FlippedFace) {
  TriangleMesh m = tetrahedron();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  EXPECT_EQ(defects_of(m), std::vector<Defect>{Defect::inconsistent_orientation});
}

TEST(CheckTopology, AllFacesFlippedIsInward) {
  TriangleMesh m = tetrahedron();
  for (auto& t : m.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(defects_of(m), std::vector<Defect>{Defect::inward_orientation});
}

TEST(CheckTopology, DegenerateFace) {
  TriangleMesh m = tetrahedron();
  m.vertices.push_back({Rational(1, 2), Rational(1, 2), 0});  // on the edge (1,0,0)-(0,1,0)
  m.triangles.push_back({1, 4, 2});                           // zero area
  auto found = defects_of(m);
  EXPECT_NE(std::find(found.begin(), found.end(), Defect::degenerate_face), found.end());
  TriangleMesh repeated = tetrahedron();
  repeated.triangles.push_back({1, 1, 2});
  found = defects_of(repeated);
  EXPECT_NE(std::find(found.begin(), found.end(), Defect::degenerate_face), found.end());
}

TEST(CheckTopology, NonManifoldEdgeAndVertex) {
  // Two tetrahedra glued along one edge: that edge has four faces.
  TriangleMesh m = tetrahedron();
  size_t base = m.vertices.size();
  m.vertices.push_back({1, 1, -1});
  m.vertices.push_back({2, 1, 0});
  // Second tetrahedron on vertices 1, 2 (the shared edge), 4, 5.
  TriangleMesh t;
  t.vertices = {m.vertices[1], m.vertices[2], m.vertices[base], m.vertices[base + 1]};
  t.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  if (six_signed_volume(t) < 0)
    for (auto& f : t.triangles) std::swap(f[1], f[2]);
  const uint32_t map[4] = {1, 2, static_cast<uint32_t>(base), static_cast<uint32_t>(base + 1)};
  for (const auto& f : t.triangles) m.triangles.push_back({map[f[0]], map[f[1]], map[f[2]]});
  auto found = defects_of(m);
  EXPECT_NE(std::find(found.begin(), found.end(), Defect::nonmanifold_edge), found.end());

  // Two tetrahedra sharing only a vertex: a pinched (non-manifold) vertex.
  TriangleMesh v = tetrahedron();
  v.vertices.push_back({-1, 0, 0});
  v.vertices.push_back({0, -1, 0});
  v.vertices.push_back({0, 0, -1});
  for (auto f : std::vector<std::array<uint32_t, 3>>{{0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}}) v.triangles.push_back(f);
  EXPECT_EQ(defects_of(v), std::vector<Defect>{Defect::nonmanifold_vertex});
}

TEST(CheckTopology, ConvexityOfPieces) {
  EXPECT_TRUE(is_convex(tetrahedron()));
  EXPECT_TRUE(is_convex(box_mesh({0, 0, 0}, {1, 2, 3})));
  // A box with one top corner pushed down below the top plane: not convex.
  TriangleMesh dent = box_mesh({0, 0, 0}, {2, 2, 2});
  dent.vertices[7].z = 1;
  EXPECT_FALSE(is_convex(dent));
}

TEST(CheckTopology, Polygons) {
  EXPECT_TRUE(check_polygon(Polygon2{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}).empty());
  auto first = [](const Polygon2& p) { return check_polygon(p).at(0).defect; };
  EXPECT_EQ(first(Polygon2{{{0, 0}, {0, 2}, {2, 2}, {2, 0}}}), Defect::clockwise_polygon);
  EXPECT_EQ(first(Polygon2{{{0, 0}, {2, 2}, {2, 0}, {0, 2}}}), Defect::not_simple_polygon);
  EXPECT_EQ(first(Polygon2{{{0, 0}, {2, 0}, {2, 0}, {0, 2}}}), Defect::degenerate_face);
}

}  // namespace
}  // namespace apart
