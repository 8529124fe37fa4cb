// Simplicity and triangulation of simple polygons (model/polygon_triangulation.h): exact answers
// against a brute-force pairwise edge test, and rings of 10^5 vertices (the hostile-file case of
// issue 34: ear clipping hung on them; ctest's timeout, not a timing, guards the hang).
#include "model/check_topology.h"
#include "model/mesh.h"
#include "model/polygon_triangulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace apart {
namespace {

bool brute_segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return cross(q - p, r - p) == 0 && dot(r - p, r - q) <= 0;  // r on the closed segment pq
  };
  int o1 = sgn(cross(b - a, c - a)), o2 = sgn(cross(b - a, d - a));
  int o3 = sgn(cross(d - c, a - c)), o4 = sgn(cross(d - c, b - c));
  return (o1 * o2 < 0 && o3 * o4 < 0) || on(a, b, c) || on(a, b, d) || on(c, d, a) || on(c, d, b);
}

// The definition, pair by pair: non-consecutive edges never meet, consecutive ones only at
// their shared vertex.
bool brute_simple(const std::vector<Vec2>& v) {
  const size_t n = v.size();
  if (n < 3) return false;
  for (size_t i = 0; i < n; ++i) {
    const Vec2 &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    if (a == b) return false;
    if (cross(b - a, c - b) == 0 && dot(b - a, c - b) < 0) return false;  // a spike: the edges overlap
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (brute_segments_meet(a, b, v[j], v[(j + 1) % n])) return false;
    }
  }
  return true;
}

Rational twice_area(const std::vector<Vec2>& ring, const std::vector<std::array<uint32_t, 3>>& triangles) {
  Rational sum = 0;
  for (const auto& t : triangles) {
    Rational twice = cross(ring[t[1]] - ring[t[0]], ring[t[2]] - ring[t[0]]);
    EXPECT_GT(twice, 0) << "every triangle counter-clockwise and not degenerate";
    sum += twice;
  }
  return sum;
}

// A star of n vertices alternating between two radii: simple, and far from convex.
std::vector<Vec2> star(size_t n, long outer, long inner) {
  std::vector<Vec2> ring;
  for (size_t i = 0; i < n; ++i) {
    const double angle = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = static_cast<double>(i % 2 == 0 ? outer : inner);
    ring.push_back({Rational(std::lround(r * std::cos(angle))), Rational(std::lround(r * std::sin(angle)))});
  }
  return ring;
}

TEST(PolygonTriangulation, AStarOfHundredThousandVerticesIsTriangulatedExactly) {
  const std::vector<Vec2> ring = star(100000, 100000000, 60000000);
  ASSERT_TRUE(is_simple_ring(ring));
  std::vector<std::array<uint32_t, 3>> triangles;
  ASSERT_TRUE(triangulate_simple_ring(ring, triangles));
  EXPECT_EQ(triangles.size(), ring.size() - 2);
  EXPECT_EQ(twice_area(ring, triangles), twice_signed_area(Polygon2{ring}));
  EXPECT_TRUE(check_polygon(Polygon2{ring}).empty());
}

TEST(PolygonTriangulation, ACrossingAmongHundredThousandVerticesIsFoundAndNamed) {
  std::vector<Vec2> ring = star(100000, 100000000, 60000000);
  std::swap(ring[50000], ring[50002]);  // two spikes swapped: their edges cross
  EXPECT_FALSE(is_simple_ring(ring));
  std::vector<std::array<uint32_t, 3>> triangles;
  EXPECT_FALSE(triangulate_simple_ring(ring, triangles));
  auto edges = meeting_edges(ring);
  ASSERT_TRUE(edges);
  EXPECT_TRUE(brute_segments_meet(ring[edges->first], ring[edges->first + 1], ring[edges->second], ring[edges->second + 1]));
  Findings found = check_polygon(Polygon2{ring});
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].defect, Defect::not_simple_polygon);
}

std::vector<Vec2> figure_eight_ring() { return {{0, 0}, {2, 2}, {4, 0}, {4, 4}, {2, 2}, {0, 4}}; }

TEST(PolygonTriangulation, TouchesRepeatsAndSpikesAreNotSimple) {
  std::vector<std::array<uint32_t, 3>> out;
  // A vertex on the interior of a non-adjacent edge (a T): CGAL's constraint walk alone would split it.
  std::vector<Vec2> touch = {{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}};
  EXPECT_FALSE(is_simple_ring(touch));
  EXPECT_FALSE(triangulate_simple_ring(touch, out));
  auto touching = meeting_edges(touch);
  ASSERT_TRUE(touching);
  EXPECT_EQ(touching->first, 0u) << "the edge the vertex lies on";
  EXPECT_TRUE(touching->second == 2 || touching->second == 3) << "an edge at the vertex (2, 0): " << touching->second;
  EXPECT_TRUE(meeting_edges(figure_eight_ring()));
  // Two lobes through one repeated vertex.
  std::vector<Vec2> figure_eight = figure_eight_ring();
  EXPECT_EQ(meeting_edges(figure_eight), (std::pair<size_t, size_t>(1, 4))) << "the two edges leaving (2, 2)";
  EXPECT_FALSE(is_simple_ring(figure_eight));
  EXPECT_FALSE(triangulate_simple_ring(figure_eight, out));
  std::vector<Vec2> spike = {{0, 0}, {4, 0}, {4, 4}, {4, 2}, {0, 4}};
  EXPECT_FALSE(is_simple_ring(spike));
  EXPECT_FALSE(triangulate_simple_ring(spike, out));
  EXPECT_TRUE(out.empty());
}

TEST(PolygonTriangulation, CollinearVerticesBecomeCornersOfTriangles) {
  // A square with two extra vertices along its bottom edge: 6 vertices, 4 triangles, none flat.
  std::vector<Vec2> ring = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 3}, {0, 3}};
  std::vector<std::array<uint32_t, 3>> triangles;
  ASSERT_TRUE(triangulate_simple_ring(ring, triangles));
  EXPECT_EQ(triangles.size(), 4u);
  EXPECT_EQ(twice_area(ring, triangles), 18);
}

TEST(PolygonTriangulation, RationalCoordinatesPastDoublesUseTheExactKernel) {
  // Thirds and 10^-400 differences: no common integer grid below 2^53, so Epeck decides.
  const Rational tiny = parse_rational("1e-400");
  std::vector<Vec2> ring = {{0, 0}, {Rational(1, 3), 0}, {Rational(1, 3), Rational(1, 3)}, {Rational(1, 6), tiny}, {0, Rational(1, 3)}};
  std::vector<std::array<uint32_t, 3>> triangles;
  ASSERT_TRUE(triangulate_simple_ring(ring, triangles));
  EXPECT_EQ(twice_area(ring, triangles), twice_signed_area(Polygon2{ring}));
  ring[3].y = -tiny;  // now below the first edge: it crosses it
  EXPECT_FALSE(is_simple_ring(ring));
  EXPECT_EQ(is_simple_ring(ring), brute_simple(ring));
}

// Property: on random small rings (many of them self-crossing, touching or collinear on a
// 5 x 5 grid) the sweep's verdict is the pairwise definition's, and a simple ring triangulates
// into n - 2 counter-clockwise triangles covering its area; a non-simple one names two meeting edges.
TEST(PolygonTriangulation, RandomRingsAgreeWithTheBruteForceDefinition) {
  std::mt19937 random(20261223);
  size_t simple_seen = 0, named = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const size_t n = 3 + random() % 7;
    std::vector<Vec2> ring;
    for (size_t i = 0; i < n; ++i) ring.push_back({Rational(static_cast<long>(random() % 5)), Rational(static_cast<long>(random() % 5))});
    const bool expected = brute_simple(ring);
    ASSERT_EQ(is_simple_ring(ring), expected) << "trial " << trial;
    std::vector<std::array<uint32_t, 3>> triangles;
    ASSERT_EQ(triangulate_simple_ring(ring, triangles), expected) << "trial " << trial;
    const auto edges = meeting_edges(ring);
    if (edges) {
      EXPECT_FALSE(expected) << "trial " << trial;
      EXPECT_TRUE(brute_segments_meet(ring[edges->first], ring[(edges->first + 1) % n], ring[edges->second], ring[(edges->second + 1) % n]))
          << "trial " << trial;
    }
    if (!expected) {
      // Whenever two non-consecutive edges meet, a pair is named (only spikes and zero-length
      // edges, consecutive overlaps, may go unnamed).
      std::vector<Vec2> r;  // without zero-length edges: edges they separate are still neighbours
      for (size_t i = 0; i < n; ++i)
        if (ring[i] != ring[(i + 1) % n]) r.push_back(ring[i]);
      bool nonconsecutive_meet = false;
      for (size_t i = 0; i < r.size(); ++i)
        for (size_t j = i + 2; j < r.size(); ++j)
          if (!(i == 0 && j == r.size() - 1) && brute_segments_meet(r[i], r[(i + 1) % r.size()], r[j], r[(j + 1) % r.size()]))
            nonconsecutive_meet = true;
      EXPECT_EQ(edges.has_value(), nonconsecutive_meet) << "trial " << trial;
      named += edges.has_value();
      continue;
    }
    ++simple_seen;
    std::vector<Vec2> ccw = ring;
    if (twice_signed_area(Polygon2{ring}) < 0) std::reverse(ccw.begin(), ccw.end());
    triangles.clear();
    ASSERT_TRUE(triangulate_simple_ring(ccw, triangles));
    EXPECT_EQ(triangles.size(), n - 2);
    EXPECT_EQ(twice_area(ccw, triangles), twice_signed_area(Polygon2{ccw}));
  }
  EXPECT_GT(simple_seen, 200u) << "the property saw enough simple rings";
  EXPECT_GT(named, 1000u) << "the property saw enough crossings";
}

TEST(PolygonTriangulation, AFaceOfTenThousandVerticesKeepsItsOrientationInATiltedPlane) {
  // The star in the plane x + 2y + 3z = 0 (z from x and y, exactly), listed clockwise seen
  // from +z: the triangles must follow the face, not the projection.
  std::vector<Vec2> flat = star(10000, 1000000, 600000);
  std::vector<Vec3> points;
  std::vector<uint32_t> face;
  for (size_t i = flat.size(); i-- > 0;) {
    face.push_back(static_cast<uint32_t>(points.size()));
    points.push_back({flat[i].x, flat[i].y, -(flat[i].x + 2 * flat[i].y) / 3});
  }
  std::vector<std::array<uint32_t, 3>> triangles;
  ASSERT_TRUE(triangulate_face(points, face, triangles));
  ASSERT_EQ(triangles.size(), face.size() - 2);
  Vec3 normal{0, 0, 0};
  for (const auto& t : triangles) {
    Vec3 n = cross(points[t[1]] - points[t[0]], points[t[2]] - points[t[0]]);
    EXPECT_LT(n.z, 0) << "clockwise from +z, like the face";
    normal = normal + n;
  }
  EXPECT_TRUE(is_zero(cross(normal, Vec3{1, 2, 3})));
}

}  // namespace
}  // namespace apart
