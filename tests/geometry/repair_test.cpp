#include "geometry/repair.h"

#include "geometry/internal/solid_checks.h"
#include "model/check_topology.h"
#include "model/polygon_triangulation.h"

#include "support/test_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

namespace apart {
namespace {

using test::tetrahedron;

TEST(Repair, DropsCollapsedTriangles) {
  TriangleMesh m = tetrahedron();
  m.triangles.push_back({1, 3, 3});
  EXPECT_FALSE(check_mesh_topology(m).empty());
  EXPECT_EQ(drop_collapsed_triangles(m), 1u);
  EXPECT_TRUE(check_mesh_topology(m).empty());
}

TEST(Repair, FillsSmallHolesExactly) {
  TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  Rational volume = six_signed_volume(box);
  TriangleMesh open = box;
  open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 2);  // the bottom square
  EXPECT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
  EXPECT_EQ(fill_holes(open, 16).filled, 1u);
  EXPECT_TRUE(check_mesh_topology(open).empty());
  EXPECT_EQ(six_signed_volume(open), volume);
}

// A fin: a box with a sliver triangle hanging on one of its edges from both sides (as OpenCASCADE
// emits where a thread ends on a face), which makes that edge non-manifold. Dropping the pair
// gives the box back, volume unchanged; a triangle given twice in the same order is no fin.
TEST(Repair, DropsFinsOnANonManifoldEdge) {
  TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  const Rational volume = six_signed_volume(box);
  TriangleMesh finned = box;
  const uint32_t tip = static_cast<uint32_t>(finned.vertices.size());
  finned.vertices.push_back({Rational(1, 2), Rational(-1, 3), 0});
  const auto edge = finned.triangles.front();
  finned.triangles.push_back({edge[0], edge[1], tip});
  finned.triangles.push_back({edge[1], edge[0], tip});
  ASSERT_FALSE(check_mesh_topology(finned).empty());
  EXPECT_EQ(six_signed_volume(finned), volume);
  EXPECT_EQ(drop_fins(finned), 1u);
  EXPECT_EQ(finned.triangles, box.triangles);
  TriangleMesh doubled = box;
  doubled.triangles.push_back(doubled.triangles.front());
  EXPECT_EQ(drop_fins(doubled), 0u);
}

// A cap: a box whose top edge from p to q has a vertex m at a third of it, used by the top face
// (split there) but not by the side face, and a zero-area triangle (p, m, q) closing the seam, as
// STL-derived models and thin tessellated faces give. Removing it splits the side triangle at m:
// the box again, same volume, every face of positive area, closed and oriented.
TEST(Repair, RemovesACapBySplittingTheTriangleAcrossItsLongEdge) {
  TriangleMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  const Rational volume = six_signed_volume(box);
  // A directed edge p -> q not along z (so that p, q and the new m are three points), and the
  // triangle T using q -> p.
  size_t T = 0;
  uint32_t p = 0, q = 0;
  bool found = false;
  for (size_t i = 0; i < box.triangles.size() && !found; ++i)
    for (int k = 0; k < 3 && !found; ++k) {
      p = box.triangles[i][k], q = box.triangles[i][(k + 1) % 3];
      for (size_t j = 0; j < box.triangles.size(); ++j)
        for (int l = 0; l < 3; ++l)
          if (box.triangles[j][l] == q && box.triangles[j][(l + 1) % 3] == p && !is_zero(cross(box.vertices[q] - box.vertices[p], {0, 0, 1}))) {
            T = j, found = true;
          }
    }
  ASSERT_TRUE(found);
  TriangleMesh capped = box;
  const uint32_t m = static_cast<uint32_t>(capped.vertices.size());
  capped.vertices.push_back(box.vertices[p] + Rational(1, 3) * (box.vertices[q] - box.vertices[p]));
  const auto t = capped.triangles[T];
  const int at = t[0] == q ? 0 : t[1] == q ? 1 : 2;  // t = (q, p, d)
  const uint32_t d = t[(at + 2) % 3];
  capped.triangles[T] = {q, m, d};
  capped.triangles.push_back({m, p, d});
  capped.triangles.push_back({p, m, q});  // the cap
  ASSERT_FALSE(check_mesh_topology(capped).empty());
  EXPECT_EQ(six_signed_volume(capped), volume);
  EXPECT_EQ(split_caps(capped), 1u);
  EXPECT_TRUE(check_mesh_topology(capped).empty());
  EXPECT_EQ(six_signed_volume(capped), volume);
  EXPECT_EQ(capped.triangles.size(), box.triangles.size() + 2);  // S and T each in two
  for (const auto& tri : capped.triangles)
    EXPECT_FALSE(is_zero(cross(capped.vertices[tri[1]] - capped.vertices[tri[0]], capped.vertices[tri[2]] - capped.vertices[tri[0]])));
  // Nothing else is a cap: a collapsed triangle (two corners on one point), a sound box.
  TriangleMesh sound = box;
  EXPECT_EQ(split_caps(sound), 0u);
  EXPECT_EQ(sound.triangles, box.triangles);
  TriangleMesh collapsed = tetrahedron();
  collapsed.triangles.push_back({1, 3, 3});
  EXPECT_EQ(split_caps(collapsed), 0u);
}

// A prism over the counter-clockwise ring, its top corners at the given heights, outward; the
// top is left out when `open_top` (a face the tessellation lost, as the survey's M2 screws had).
TriangleMesh prism(const std::vector<Vec2>& ring, const std::vector<Rational>& heights, bool open_top) {
  TriangleMesh m;
  const uint32_t n = static_cast<uint32_t>(ring.size());
  for (const Vec2& p : ring) m.vertices.push_back({p.x, p.y, 0});
  for (uint32_t i = 0; i < n; ++i) m.vertices.push_back({ring[i].x, ring[i].y, heights[i]});
  std::vector<std::array<uint32_t, 3>> cap;
  EXPECT_TRUE(triangulate_simple_ring(ring, cap));
  for (const auto& t : cap) {
    m.triangles.push_back({t[0], t[2], t[1]});  // the bottom faces down
    if (!open_top) m.triangles.push_back({n + t[0], n + t[1], n + t[2]});
  }
  for (uint32_t i = 0, j = 1; i < n; ++i, j = (i + 1) % n) {
    m.triangles.push_back({i, j, n + j});
    m.triangles.push_back({i, n + j, n + i});
  }
  return m;
}

// A comb of 24 corners (five notches down from its top side): no fan from most of them stays inside it.
std::vector<Vec2> comb() {
  std::vector<Vec2> ring{{0, 0}, {22, 0}, {22, 10}};
  for (int notch = 5; notch >= 1; --notch) {
    const Rational x = Rational(4 * notch);
    for (const Vec2& p : std::vector<Vec2>{{x, 10}, {x, 3}, {x - 2, 3}, {x - 2, 10}}) ring.push_back(p);
  }
  ring.push_back({0, 10});
  return ring;
}

TEST(Repair, ClosesALostPlanarFaceOfAnySizeExactly) {
  const std::vector<Vec2> ring = comb();
  ASSERT_GT(ring.size(), 16u);
  const std::vector<Rational> flat(ring.size(), Rational(7));
  const TriangleMesh whole = prism(ring, flat, false);
  TriangleMesh open = prism(ring, flat, true);
  ASSERT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
  const size_t before = open.triangles.size();
  const HoleFills fills = fill_holes(open, 16);
  EXPECT_EQ(fills.filled, 1u);
  EXPECT_EQ(fills.patched, 0u);
  EXPECT_EQ(fills.largest, ring.size());
  EXPECT_EQ(open.triangles.size() - before, ring.size() - 2);
  EXPECT_TRUE(check_mesh_topology(open).empty());
  EXPECT_EQ(internal::self_intersections(open).pairs, 0u);
  EXPECT_EQ(six_signed_volume(open), six_signed_volume(whole));  // the lost face itself
  // The same loop closed by a fan (allowed up to its size) cuts the comb's teeth.
  TriangleMesh fanned = prism(ring, flat, true);
  fill_holes(fanned, ring.size());
  EXPECT_GT(internal::self_intersections(fanned).pairs, 0u);
}

TEST(Repair, PatchesALostCurvedFace) {
  std::vector<Vec2> ring;
  std::vector<Rational> crown;
  for (int k = 0; k < 20; ++k) {  // a 20-gon of integer corners, its top rising and falling
    const double a = 2 * M_PI * k / 20;
    ring.push_back({Rational(static_cast<long>(std::lround(100 * std::cos(a)))), Rational(static_cast<long>(std::lround(100 * std::sin(a))))});
    crown.push_back(Rational(50 + (k % 2) * 5));
  }
  TriangleMesh open = prism(ring, crown, true);
  const HoleFills fills = fill_holes(open, 16);
  EXPECT_EQ(fills.filled, 1u);
  EXPECT_EQ(fills.patched, 1u);
  EXPECT_TRUE(check_mesh_topology(open).empty());
  EXPECT_EQ(internal::self_intersections(open).pairs, 0u);
  // Between the prisms cut flat at the crown's low and high corners.
  const TriangleMesh low = prism(ring, std::vector<Rational>(20, Rational(50)), false);
  const TriangleMesh high = prism(ring, std::vector<Rational>(20, Rational(55)), false);
  EXPECT_GT(six_signed_volume(open), six_signed_volume(low));
  EXPECT_LT(six_signed_volume(open), six_signed_volume(high));
}

// A lost face whose polygon would cut another lobe of the solid (a tetrahedron through the
// face's plane): no fill is kept, and the solid stays refused as open.
TEST(Repair, LeavesAHoleOpenWhereTheFillWouldCutTheSolid) {
  const std::vector<Vec2> ring = comb();
  TriangleMesh open = prism(ring, std::vector<Rational>(ring.size(), Rational(7)), true);
  const uint32_t base = static_cast<uint32_t>(open.vertices.size());
  for (const Vec3& v : std::vector<Vec3>{{1, 1, 5}, {2, 1, 5}, {1, 2, 5}, {1, 1, 9}}) open.vertices.push_back(v);  // through z = 7
  for (const auto& t : tetrahedron().triangles) open.triangles.push_back({base + t[0], base + t[1], base + t[2]});
  const HoleFills fills = fill_holes(open, 16);
  EXPECT_EQ(fills.filled, 0u);
  EXPECT_EQ(fills.left_open, 1u);
  EXPECT_EQ(check_mesh_topology(open).front().defect, Defect::open_boundary);
}

// Two unit cubes of one solid, the second from `second_low`, as one mesh with one vertex per
// point: from (1, 1, 1) they touch at that corner, a pinched vertex.
// Closed meshes as one, a vertex per point: where they touch they share vertices.
TriangleMesh merged(const std::vector<TriangleMesh>& meshes) {
  std::map<std::array<Rational, 3>, uint32_t> index;
  TriangleMesh out;
  auto id = [&](const Vec3& p) {
    const auto [it, inserted] = index.emplace(std::array<Rational, 3>{p.x, p.y, p.z}, static_cast<uint32_t>(out.vertices.size()));
    if (inserted) out.vertices.push_back(p);
    return it->second;
  };
  for (const TriangleMesh& m : meshes)
    for (const auto& t : m.triangles) out.triangles.push_back({id(m.vertices[t[0]]), id(m.vertices[t[1]]), id(m.vertices[t[2]])});
  return out;
}

TriangleMesh pinched_cubes(const Vec3& second_low) {
  return merged({box_mesh({0, 0, 0}, {1, 1, 1}), box_mesh(second_low, second_low + Vec3{1, 1, 1})});
}

// Triangles joined through shared vertices: how many surfaces the mesh has.
size_t components(const TriangleMesh& m) {
  std::vector<size_t> root(m.vertices.size());
  for (size_t v = 0; v < root.size(); ++v) root[v] = v;
  auto find = [&](size_t v) {
    while (root[v] != v) v = root[v] = root[root[v]];
    return v;
  };
  for (const auto& t : m.triangles) root[find(t[1])] = find(t[0]), root[find(t[2])] = find(t[0]);
  std::set<size_t> roots;
  for (const auto& t : m.triangles) roots.insert(find(t[0]));
  return roots.size();
}

// A triangular prism over z in [0, 1] on the corners (0, 0), p, q (counter-clockwise).
TriangleMesh prism(const Vec2& p, const Vec2& q) {
  TriangleMesh m;
  for (const Rational& z : {Rational(0), Rational(1)})
    for (const Vec2& c : {Vec2{0, 0}, p, q}) m.vertices.push_back({c.x, c.y, z});
  m.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  return m;
}

// Split, each fan gets its own copy of the corner: the topology is sound, the volume the same,
// and the two lobes touching at that one point are no self-intersection; lobes that cross each
// other at the shared point still are.
TEST(Repair, SplitsAPinchedVertexIntoOnePerFanAndTheTouchIsNoCut) {
  TriangleMesh m = pinched_cubes({1, 1, 1});
  ASSERT_EQ(m.vertices.size(), 15u);
  const Rational volume = six_signed_volume(m);
  EXPECT_EQ(volume, 12);  // two unit cubes
  EXPECT_EQ(check_mesh_topology(m).front().defect, Defect::nonmanifold_vertex);
  EXPECT_EQ(split_pinched_vertices(m), 1u);
  EXPECT_EQ(m.vertices.size(), 16u);
  EXPECT_TRUE(check_mesh_topology(m).empty());
  EXPECT_EQ(six_signed_volume(m), volume);
  EXPECT_EQ(internal::self_intersections(m).pairs, 0u);
  EXPECT_EQ(split_pinched_vertices(m), 0u);  // nothing left to split

  // A tetrahedron on the cube's corner (1, 1, 1), one corner inside the cube and two outside:
  // its faces cross the cube's near the shared point, which the sectors there show.
  TriangleMesh poke = box_mesh({0, 0, 0}, {1, 1, 1});
  uint32_t corner = 0;
  while (poke.vertices[corner] != Vec3{1, 1, 1}) ++corner;
  const uint32_t base = static_cast<uint32_t>(poke.vertices.size());
  const Rational half(1, 2);
  for (const Vec3& p : {Vec3{half, half, half}, Vec3{half, half, 3}, Vec3{3, half, half}}) poke.vertices.push_back(p);
  TriangleMesh tetra{poke.vertices, {{corner, base + 1, base}, {corner, base + 2, base + 1}, {corner, base, base + 2}, {base, base + 1, base + 2}}};
  if (six_signed_volume(tetra) < 0)  // its faces outward
    for (auto& t : tetra.triangles) std::swap(t[1], t[2]);
  poke.triangles.insert(poke.triangles.end(), tetra.triangles.begin(), tetra.triangles.end());
  EXPECT_EQ(split_pinched_vertices(poke), 1u);
  EXPECT_GT(internal::self_intersections(poke).pairs, 0u);
}

// Lobes touching along an edge (two cubes on opposite quadrants of it; three prisms around the z
// axis): the edge held by 4 or 6 triangles becomes one edge per wedge, its ends split with it; the
// topology is sound, the volume the same, and the touch along the line is no self-intersection.
// A tetrahedron through the shared edge still is one; two faces folded onto one angle are left.
TEST(Repair, SplitsANonManifoldEdgeIntoOnePerWedgeAndTheTouchIsNoCut) {
  for (int lobes : {2, 3}) {
    TriangleMesh m = lobes == 2 ? pinched_cubes({1, 1, 0})
                                : merged({prism({2, 0}, {2, 1}), prism({-1, 2}, {-2, 1}), prism({-1, -2}, {1, -2})});
    const Rational volume = six_signed_volume(m);
    EXPECT_EQ(volume, lobes == 2 ? 12 : 3 * (2 + 3 + 4));  // 6 x (1, 1, 3/2 and 2 in cross-section area)
    const auto defects = check_mesh_topology(m);
    ASSERT_FALSE(defects.empty());
    EXPECT_EQ(defects.front().defect, Defect::nonmanifold_edge) << lobes << " lobes";
    const size_t vertices = m.vertices.size();
    size_t edges = 0;
    EXPECT_EQ(split_pinched_vertices(m, &edges), static_cast<size_t>(2 * (lobes - 1)));  // both ends, per extra lobe
    EXPECT_EQ(edges, 1u);
    EXPECT_EQ(m.vertices.size(), vertices + 2 * (lobes - 1));
    EXPECT_TRUE(check_mesh_topology(m).empty()) << lobes << " lobes";
    EXPECT_EQ(components(m), static_cast<size_t>(lobes)) << "one surface a lobe, not joined through the edge";
    EXPECT_EQ(six_signed_volume(m), volume);
    EXPECT_EQ(internal::self_intersections(m).pairs, 0u) << lobes << " lobes";
    EXPECT_EQ(split_pinched_vertices(m), 0u);
  }
  // A tetrahedron on the cube's edge x = y = 1 with a corner inside the cube: it crosses the cube.
  TriangleMesh cube = box_mesh({0, 0, 0}, {1, 1, 1});
  TriangleMesh poke = merged({cube, [] {
                                TriangleMesh t;
                                const Rational half(1, 2);
                                t.vertices = {{1, 1, 0}, {1, 1, 1}, {half, half, half}, {3, 2, half}};
                                t.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
                                if (six_signed_volume(t) < 0)
                                  for (auto& tri : t.triangles) std::swap(tri[1], tri[2]);
                                return t;
                              }()});
  // Its faces about the edge do not alternate in sense (one lies inside the cube's wedge): the
  // edge is not split and stays a defect (the solid is refused, never read as two touching lobes).
  size_t poke_edges = 0;
  split_pinched_vertices(poke, &poke_edges);
  EXPECT_EQ(poke_edges, 0u);
  ASSERT_FALSE(check_mesh_topology(poke).empty());
  EXPECT_EQ(check_mesh_topology(poke).front().defect, Defect::nonmanifold_edge);
  // Split by hand all the same (each face its own copy of the edge's ends), the crossing shows.
  TriangleMesh apart = merged({cube});
  const uint32_t base = static_cast<uint32_t>(apart.vertices.size());
  for (const auto& t : poke.triangles) {
    bool of_cube = true;
    for (uint32_t v : t) of_cube = of_cube && std::find(apart.vertices.begin(), apart.vertices.end(), poke.vertices[v]) != apart.vertices.end();
    if (of_cube) continue;
    std::array<uint32_t, 3> copy{};
    for (int k = 0; k < 3; ++k) copy[k] = base + t[k], void();
    apart.triangles.push_back(copy);
  }
  apart.vertices.resize(base + poke.vertices.size());
  for (size_t v = 0; v < poke.vertices.size(); ++v) apart.vertices[base + v] = poke.vertices[v];
  EXPECT_GT(internal::self_intersections(apart).pairs, 0u);
  // Two cubes sharing an edge where one more triangle pair lies folded at a cube face's angle:
  // the order about the edge is not decided, nothing is split there.
  TriangleMesh folded = pinched_cubes({1, 1, 0});
  uint32_t a = 0, b = 0;
  for (uint32_t v = 0; v < folded.vertices.size(); ++v) {
    if (folded.vertices[v] == Vec3{1, 1, 0}) a = v;
    if (folded.vertices[v] == Vec3{1, 1, 1}) b = v;
  }
  folded.vertices.push_back({0, 1, 0});
  const uint32_t c = static_cast<uint32_t>(folded.vertices.size() - 1);
  folded.triangles.push_back({a, b, c});
  folded.triangles.push_back({b, a, c});
  size_t folded_edges = 0;
  split_pinched_vertices(folded, &folded_edges);
  EXPECT_EQ(folded_edges, 0u);
}

TEST(Repair, ParsesRepairNames) {
  RepairOptions all = parse_repairs({"all"});
  EXPECT_TRUE(all.collapsed && all.caps && all.fins && all.pinches && all.holes);
  EXPECT_TRUE(parse_repairs({"pinches"}).pinches);
  RepairOptions one = parse_repairs({"holes"});
  EXPECT_TRUE(one.holes && !one.collapsed && !one.caps);
  EXPECT_TRUE(parse_repairs({"caps"}).caps);
  EXPECT_THROW(parse_repairs({"glue"}), std::invalid_argument);
}

}  // namespace
}  // namespace apart
