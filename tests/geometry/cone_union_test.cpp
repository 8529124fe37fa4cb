// The union's boundary arcs (geometry/cone_union.h) against an independent reading: the
// arrangement of every cone's rim and the returned arcs, each of its edges and faces given its
// status by the closed-union test (blocking/closed_union.h, no projection). An edge is on the
// boundary exactly when its status differs from a face beside it; the arcs must hold every such
// edge and no other.
#include "blocking/closed_union.h"
#include "geometry/cone_merge.h"
#include "geometry/cone_union.h"
#include "geometry/sphere_arrangement.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

namespace apart {
namespace {

using Cone = std::vector<Vec3>;  // rays in order

std::vector<IntegerVector> normals_of(const Cone& rays) {
  const int turn = sgn(dot(rays[0], cross(rays[1], rays[2])));
  std::vector<IntegerVector> out;
  for (size_t k = 0; k < rays.size(); ++k) {
    const Vec3 &a = rays[k], &b = rays[(k + 1) % rays.size()];
    out.emplace_back(primitive(turn > 0 ? cross(b, a) : cross(a, b)));  // n.(other rays) < 0
  }
  return out;
}

bool in_interior(const Vec3& d, const std::vector<Cone>& cones) {
  const IntegerVector at(d);
  std::vector<std::vector<IntegerVector>> holding;
  for (const Cone& c : cones) {
    std::vector<IntegerVector> n = normals_of(c);
    if (std::all_of(n.begin(), n.end(), [&](const IntegerVector& v) { return sign_of_dot(v, at) <= 0; })) holding.push_back(std::move(n));
  }
  return !holding.empty() && inside_union_of_closed_cones(at, holding);
}

bool on_arc(const Vec3& p, const GreatArc& a) {
  return dot(p, a.normal) == 0 && dot(cross(a.source, p), a.normal) >= 0 && dot(cross(p, a.target), a.normal) >= 0;
}

// Returns how many boundary edges the reference found.
size_t expect_boundary(const std::vector<Cone>& cones, const std::string& what) {
  const std::vector<GreatArc> arcs = union_boundary_arcs(cones);
  std::vector<GreatArc> all = arcs;
  for (const Cone& c : cones)
    for (size_t k = 0; k < c.size(); ++k) {
      const Vec3 &s = c[k], &t = c[(k + 1) % c.size()];
      all.push_back({s, t, primitive(cross(s, t)), false});
    }
  const SphereArrangement arrangement = arrange_great_arcs(all);
  std::vector<bool> face(arrangement.faces.size());
  for (size_t f = 0; f < face.size(); ++f) face[f] = in_interior(arrangement.faces[f].interior, cones);
  size_t boundary = 0;
  for (const SphereArrangement::Edge& e : arrangement.edges) {
    const bool status = in_interior(e.interior, cones);
    const bool changes = status != face[e.left] || status != face[e.right];
    const bool returned = std::any_of(arcs.begin(), arcs.end(), [&](const GreatArc& a) { return on_arc(e.interior, a); });
    boundary += changes;
    EXPECT_EQ(changes, returned) << what << ": edge through " << to_string(e.interior) << (changes ? " bounds the union" : " is inside or outside it");
  }
  return boundary;
}

Cone random_cone(std::mt19937& rng, const Vec3& centre, int spread, bool parallelogram) {
  std::uniform_int_distribution<int> offset(-spread, spread);
  for (;;) {
    Cone c;
    const size_t corners = parallelogram ? 4 : 3;
    for (size_t k = 0; k < corners; ++k) c.push_back(Rational(4 * spread) * centre + Vec3{Rational(offset(rng)), Rational(offset(rng)), Rational(offset(rng))});
    if (parallelogram) c[3] = c[0] + c[2] - c[1];
    // Convex and not flat: every consecutive triple turns the same way.
    int turn = 0;
    bool convex = true;
    for (size_t k = 0; k < corners && convex; ++k) {
      const int t = sgn(dot(c[k], cross(c[(k + 1) % corners], c[(k + 2) % corners])));
      convex = t != 0 && (turn == 0 || t == turn);
      turn = t;
    }
    if (convex) return c;
  }
}

TEST(ConeUnion, BoundaryArcsAreExactlyWhereTheUnionsInteriorEnds) {
  std::mt19937 rng(36);
  size_t boundary = 0;
  // Centres on the cube's faces, its seams (x = y) and corners (x = y = z), so that cones cross
  // from one face's square into the next.
  const std::vector<Vec3> centres = {{1, 0, 0}, {0, -1, 0}, {1, 1, 0}, {-1, 1, 1}, {1, 1, 1}, {0, 1, -1}, {3, 1, -2}};
  for (int round = 0; round < 24; ++round) {
    std::vector<Cone> cones;
    const Vec3& centre = centres[static_cast<size_t>(round) % centres.size()];
    for (int k = 0; k < 3 + round % 5; ++k) cones.push_back(random_cone(rng, centre, 3 + round % 3, k % 2 == 1));
    boundary += expect_boundary(cones, "round " + std::to_string(round));
  }
  EXPECT_GT(boundary, 100u);
}

// Two triangles sharing a diagonal (as neighbouring patches do): the diagonal is inside the
// union, not on its boundary; and a cone with an edge on the seam x = y between the faces +x and
// +y, whose arc is returned once (by the face of the lower axis).
TEST(ConeUnion, SharedEdgesAreInsideAndSeamEdgesComeOnce) {
  const Vec3 a{5, -1, -1}, b{5, 1, -1}, c{5, 1, 1}, d{5, -1, 1};
  const std::vector<Cone> split = {{a, b, c}, {a, c, d}};
  EXPECT_EQ(expect_boundary(split, "split square"), 4u);
  for (const GreatArc& arc : union_boundary_arcs(split)) EXPECT_FALSE(on_arc(Vec3{10, 0, 0}, arc));  // a + c, on the diagonal

  const std::vector<Cone> seam = {{{2, 2, -1}, {3, 1, 0}, {2, 2, 1}}};
  EXPECT_EQ(expect_boundary(seam, "edge on the seam"), 3u);
  size_t on_seam = 0;
  for (const GreatArc& arc : union_boundary_arcs(seam)) on_seam += on_arc(Vec3{1, 1, 0}, arc);
  EXPECT_EQ(on_seam, 1u);
}

// Merged neighbours (geometry/cone_merge.h) against the cones as given: at every face, edge and
// vertex of the arrangement of both sets' rims, in the union's interior for both or for neither;
// and the union's boundary arcs are still exactly where that interior ends.
void expect_same_union(const std::vector<Cone>& given, const std::string& what, ConeMergeStats* stats = nullptr) {
  ConeMergeStats s;
  const std::vector<Cone> merged = merge_adjacent_cones(given, 48, &s);
  if (stats) *stats = s;
  std::vector<GreatArc> rims;
  for (const std::vector<Cone>* set : {&given, &merged})
    for (const Cone& c : *set)
      for (size_t k = 0; k < c.size(); ++k) rims.push_back({c[k], c[(k + 1) % c.size()], primitive(cross(c[k], c[(k + 1) % c.size()])), false});
  const SphereArrangement arrangement = arrange_great_arcs(rims);
  std::vector<Vec3> probes;
  for (const auto& f : arrangement.faces) probes.push_back(f.interior);
  for (const auto& e : arrangement.edges) probes.push_back(e.interior);
  for (const auto& v : arrangement.vertices) probes.push_back(v.point);
  for (const Vec3& d : probes) EXPECT_EQ(in_interior(d, given), in_interior(d, merged)) << what << " at " << to_string(d);
  for (const Cone& c : merged) {
    ASSERT_GE(c.size(), 3u) << what;
    for (size_t k = 0; k < c.size(); ++k)  // convex, counter-clockwise, every turn strict
      EXPECT_GT(sgn(dot(c[k], cross(c[(k + 1) % c.size()], c[(k + 2) % c.size()]))), 0) << what;
  }
  expect_boundary(merged, what + ", merged");
}

// Points of a surface seen from the origin, triangulated on a grid (neighbours share rays
// exactly, as a part pair's patches do); height(i, j) gives the surface.
std::vector<Cone> grid_patches(int n, const std::function<Vec3(int, int)>& point, bool flip_alternate = false) {
  std::vector<Cone> out;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1), d = point(i, j + 1);
      out.push_back({a, b, c});
      out.push_back(flip_alternate && (i + j) % 2 ? Cone{d, c, a} : Cone{a, c, d});  // either sense is allowed
    }
  return out;
}

TEST(ConeMerge, APlaneOfPatchesJoinsIntoFewConesWithTheSameUnion) {
  ConeMergeStats stats;
  expect_same_union(grid_patches(6, [](int i, int j) { return Vec3{Rational(i - 3), Rational(j - 3), Rational(20)}; }, true),
                    "a flat grid", &stats);
  EXPECT_EQ(stats.cones_in, 72u);
  EXPECT_LE(stats.cones_out, 4u);  // convex pieces of one square, bounded by max_rays
}

TEST(ConeMerge, CurvedFoldedAndNonConvexSurfacesKeepTheirUnion) {
  // A dome seen from inside (its cones convexly curved), a saddle, and a surface folding over
  // itself as seen from the origin (a cone's neighbour on the same side of their edge).
  expect_same_union(grid_patches(5, [](int i, int j) { return Vec3{Rational(i - 2), Rational(j - 2), Rational(12 - (i - 2) * (i - 2) - (j - 2) * (j - 2))}; }), "a dome");
  expect_same_union(grid_patches(5, [](int i, int j) { return Vec3{Rational(i - 2), Rational(j - 2), Rational(12 + (i - 2) * (i - 2) - (j - 2) * (j - 2))}; }), "a saddle");
  expect_same_union(grid_patches(6, [](int i, int j) { return Vec3{Rational(i < 3 ? i : 6 - i) + Rational(j % 2, 3), Rational(j - 3), Rational(10 + i)}; }), "a fold");
  // An L of squares: the reflex corner must stay.
  std::vector<Cone> l_shape;
  for (const auto& [x, y] : {std::pair{0, 0}, {1, 0}, {2, 0}, {0, 1}, {0, 2}}) {
    const Vec3 a{Rational(x), Rational(y), 9}, b{Rational(x + 1), Rational(y), 9}, c{Rational(x + 1), Rational(y + 1), 9}, d{Rational(x), Rational(y + 1), 9};
    l_shape.push_back({a, b, c});
    l_shape.push_back({a, c, d});
  }
  ConeMergeStats stats;
  expect_same_union(l_shape, "an L", &stats);
  EXPECT_GE(stats.cones_out, 2u);  // an L is not convex
}

TEST(ConeMerge, RandomConesAndDuplicatesKeepTheirUnion) {
  std::mt19937 rng(37);
  for (int round = 0; round < 12; ++round) {
    std::vector<Cone> cones;
    for (int k = 0; k < 4 + round % 4; ++k) cones.push_back(random_cone(rng, {1, Rational(round % 3), -1}, 3, k % 2 == 0));
    cones.push_back(cones[0]);  // a duplicate shares every edge in the same sense
    cones.push_back({cones[1].rbegin(), cones[1].rend()});
    expect_same_union(cones, "random round " + std::to_string(round));
  }
}

}  // namespace
}  // namespace apart
