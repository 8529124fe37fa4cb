// Continuous cells from the blocked regions' boundaries (blocking/boundary_cells.h) against the
// arrangement of every cone circle (blocking/direction_cells.h), which is independent code: the
// sphere arrangement wrapper must reproduce the old cells from whole circles, and the new cells
// must carry exactly the blocking graphs the old ones carry.
#include "blocking/boundary_cells.h"
#include "blocking/cone_table.h"

#include "datasets/families.h"
#include "datasets/random_cells.h"
#include "geometry/check_assembly.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <random>
#include <set>

namespace apart {
namespace {

std::map<int, size_t> counts(const std::vector<DirectionCell>& cells) {
  std::map<int, size_t> out;
  for (const DirectionCell& c : cells) ++out[c.dimension];
  return out;
}

std::vector<int> signs(const std::vector<Vec3>& planes, const Vec3& d) {
  std::vector<int> s;
  for (const Vec3& p : planes) s.push_back(sgn(dot(p, d)));
  return s;
}

TEST(SphereArrangement, WholeCirclesGiveTheCellsOfSphereCells) {
  std::mt19937 rng(7);
  for (int round = 0; round < 40; ++round) {
    std::vector<Vec3> planes;
    for (int k = 0; k < 2 + round % 6; ++k) planes.push_back(primitive(datasets::random_direction(rng, 3)));
    std::vector<GreatArc> arcs;
    for (const Vec3& p : planes) arcs.push_back({{}, {}, p, true});
    SphereArrangement arr = arrange_great_arcs(arcs);
    std::vector<DirectionCell> old = sphere_cells(planes);
    std::map<int, size_t> expected = counts(old);
    EXPECT_EQ(arr.vertices.size(), expected[0]) << "round " << round;
    EXPECT_EQ(arr.edges.size(), expected[1]) << "round " << round;
    EXPECT_EQ(arr.faces.size(), expected[2]) << "round " << round;
    // Every face representative avoids every circle and the faces' sign vectors are those of the
    // old faces; every edge representative is on exactly the circles of its edge.
    std::set<std::vector<int>> old_faces, new_faces;
    for (const DirectionCell& c : old)
      if (c.dimension == 2) old_faces.insert(signs(planes, c.representative));
    for (const auto& f : arr.faces) {
      std::vector<int> s = signs(planes, f.interior);
      EXPECT_EQ(std::count(s.begin(), s.end(), 0), 0);
      new_faces.insert(s);
    }
    EXPECT_EQ(new_faces, old_faces) << "round " << round;
    for (const auto& e : arr.edges) {
      EXPECT_EQ(dot(e.normal, e.interior), 0);
      // the left face lies on the normal's positive side
      EXPECT_GT(dot(e.normal, arr.faces[e.left].interior), 0);
      EXPECT_LT(dot(e.normal, arr.faces[e.right].interior), 0);
    }
  }
}

TEST(SphereArrangement, ArcsCutOnlyWhereTheyRun) {
  // Two quarter arcs of the equator and of a meridian that cross at (1, 0, 0), and nothing else:
  // one face (the sphere less a cross), one vertex where they cross, four ends, four edges.
  SphereArrangement arr = arrange_great_arcs({{{0, -1, 0}, {0, 1, 0}, {0, 0, 1}, false}, {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, false}});
  EXPECT_EQ(arr.faces.size(), 1u);
  EXPECT_EQ(arr.vertices.size(), 5u);
  EXPECT_EQ(arr.edges.size(), 4u);
  EXPECT_EQ(arrange_great_arcs({}).faces.size(), 1u);
}

TEST(BoundaryCells, RimsOfOneCone) {
  // The cone of directions with x > 0, y > 0, z > 0 (normals -x, -y, -z): three quarter arcs.
  EXPECT_EQ(cone_boundary_arcs({{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}}).size(), 3u);
  // A half-space: its whole circle; a wedge of two faces: two half circles; an empty cone: none.
  auto half = cone_boundary_arcs({{0, 0, 1}});
  ASSERT_EQ(half.size(), 1u);
  EXPECT_TRUE(half[0].full);
  EXPECT_EQ(cone_boundary_arcs({{0, 0, 1}, {1, 0, 0}}).size(), 2u);
  EXPECT_TRUE(cone_boundary_arcs({{0, 0, 1}, {0, 0, -2}}).empty());
  // A redundant face (x + y > 0 is implied by x > 0, y > 0) contributes nothing.
  EXPECT_EQ(cone_boundary_arcs({{-1, 0, 0}, {0, -1, 0}, {-1, -1, 0}, {0, 0, -1}}).size(), 3u);
}

// A cell's blocking graph, global and local, as one comparable value.
std::string graph_of(const BlockingTable& t, size_t cell) {
  std::string key;
  for (size_t p = 0; p < t.part_count(); ++p)
    for (Scope s : {Scope::global, Scope::local}) key += to_string(t.blockers(p, cell, s), t.part_names()) + ";";
  return key;
}

struct Graphs {
  std::set<std::string> all, faces;
};
Graphs graphs_of(const BlockingTable& t) {
  Graphs g;
  for (size_t c = 0; c < t.cell_count(); ++c) {
    g.all.insert(graph_of(t, c));
    if (t.cells()[c].dimension == 2) g.faces.insert(graph_of(t, c));
  }
  return g;
}

// The old cells refine the new ones (they cut along every circle): the set of graphs over all
// cells and over the faces (the generic directions) must be the same, with fewer or as many cells.
void expect_same_graphs(const Assembly& a, const std::string& name, size_t& old_cells, size_t& new_cells) {
  BlockingTable fresh = build_cone_table(a), old = build_cone_table(a, {}, nullptr, {.region_boundaries = false});
  Graphs g = graphs_of(fresh), h = graphs_of(old);
  EXPECT_EQ(g.all, h.all) << name;
  EXPECT_EQ(g.faces, h.faces) << name;
  EXPECT_LE(fresh.cell_count(), old.cell_count()) << name;
  old_cells += old.cell_count(), new_cells += fresh.cell_count();
}

TEST(BoundaryCells, SameBlockingGraphsAsEveryCircleOnRandomAssemblies) {
  std::mt19937 rng(11);
  size_t old_cells = 0, new_cells = 0;
  for (int k = 0; k < 60; ++k) {
    datasets::RandomAssemblyOptions options{3 + k % 5, 2 + k % 3, k % 3 == 0, k % 4 == 1};
    Assembly a = datasets::random_assembly(rng, options);
    expect_same_graphs(a, "random " + std::to_string(k), old_cells, new_cells);
  }
  std::cout << "[ cells    ] 60 random assemblies: " << old_cells << " cells from every circle, " << new_cells
            << " from the region boundaries\n";
}

TEST(BoundaryCells, SameBlockingGraphsAsEveryCircleOnStickAssemblies) {
  size_t old_cells = 0, new_cells = 0;
  expect_same_graphs(datasets::woodpile(4), "woodpile 4", old_cells, new_cells);
  expect_same_graphs(datasets::log_cabin(4), "log cabin 4", old_cells, new_cells);
  expect_same_graphs(datasets::plate_stack(2), "plate stack 2", old_cells, new_cells);
  EXPECT_LT(new_cells, old_cells);
  std::cout << "[ cells    ] woodpile 4, log cabin 4, plate stack 2: " << old_cells << " cells from every circle, "
            << new_cells << " from the region boundaries\n";
}

}  // namespace
}  // namespace apart
