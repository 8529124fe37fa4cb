// Simple polygons by CGAL: the simplicity sweep (Polygon_2's is_simple_2) and the constrained
// Delaunay triangulation, both exact. Rings whose coordinates are integers below 2^53 over one
// denominator (every decimal input: a similarity) run on Epick's exact predicates over doubles;
// others on Epeck. No construction is ever needed: the triangulation of a simple ring only joins
// its own vertices, and the No_constraint_intersection tag turns any crossing into an exception
// instead of an (inexact, on Epick) intersection point.
#include "model/polygon_triangulation.h"

#include "model/integer_coordinates.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <deque>
#include <type_traits>

namespace apart {
namespace {

// The ring's points in kernel K: on Epick the integer coordinates (exact doubles), else the rationals.
template <class K>
std::vector<typename K::Point_2> kernel_points(const std::vector<Vec2>& ring, const IntegerCoordinates* integers) {
  std::vector<typename K::Point_2> points;
  points.reserve(ring.size());
  for (size_t i = 0; i < ring.size(); ++i) {
    if constexpr (std::is_same_v<K, CGAL::Epick>)
      points.emplace_back(static_cast<double>(integers->points[i][0]), static_cast<double>(integers->points[i][1]));
    else
      points.emplace_back(typename K::FT(ring[i].x), typename K::FT(ring[i].y));
  }
  return points;
}

std::optional<IntegerCoordinates> exact_doubles(const std::vector<Vec2>& ring) {
  std::vector<Vec3> lifted;
  lifted.reserve(ring.size());
  for (const Vec2& p : ring) lifted.push_back({p.x, p.y, 0});
  return integer_coordinates(lifted, 53);
}

template <class K>
bool simple(const std::vector<typename K::Point_2>& points) {
  return CGAL::is_simple_2(points.begin(), points.end(), K());
}

template <class K>
struct RingTriangulation {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<uint32_t, K>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<int, K, CGAL::Constrained_triangulation_face_base_2<K>>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Cdt = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;
  Cdt cdt;
  bool repeated_vertex = false;
  std::optional<size_t> crossing_edge;  // the first edge whose constraint met an earlier one
};

// The ring's vertices, then its edges as constraints, in order. A simple ring gives n vertices and
// n constrained edges; a crossing throws at the edge that meets an earlier one; a vertex on an
// edge's interior splits that edge's constraint (more than n constrained edges).
template <class K>
void constrain(const std::vector<typename K::Point_2>& points, RingTriangulation<K>& t) {
  std::vector<std::pair<typename K::Point_2, uint32_t>> with_index;
  with_index.reserve(points.size());
  for (size_t i = 0; i < points.size(); ++i) with_index.emplace_back(points[i], static_cast<uint32_t>(i));
  t.cdt.insert(with_index.begin(), with_index.end());  // spatially sorted
  if (t.cdt.number_of_vertices() != points.size()) {
    t.repeated_vertex = true;
    return;
  }
  std::vector<typename RingTriangulation<K>::Cdt::Vertex_handle> vertex(points.size());
  for (auto v = t.cdt.finite_vertices_begin(); v != t.cdt.finite_vertices_end(); ++v) vertex[v->info()] = v;
  for (size_t i = 0; i < points.size(); ++i) {
    try {
      t.cdt.insert_constraint(vertex[i], vertex[(i + 1) % points.size()]);
    } catch (const typename RingTriangulation<K>::Cdt::Intersection_of_constraints_exception&) {
      t.crossing_edge = i;
      return;
    }
  }
}

// The faces inside (nesting level 1, counted in constraints crossed from the infinite face) are
// the triangles; false unless the ring was simple.
template <class K>
bool triangulate(const std::vector<typename K::Point_2>& points, std::vector<std::array<uint32_t, 3>>& out) {
  RingTriangulation<K> t;
  constrain(points, t);
  if (t.repeated_vertex || t.crossing_edge) return false;
  auto& cdt = t.cdt;
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info() = -1;
  // Breadth first by level: the faces reached without crossing a constraint share a level.
  std::deque<typename RingTriangulation<K>::Cdt::Face_handle> level, next;
  cdt.infinite_face()->info() = 0;
  level.push_back(cdt.infinite_face());
  for (int depth = 0; !level.empty(); ++depth) {
    while (!level.empty()) {
      auto f = level.front();
      level.pop_front();
      for (int k = 0; k < 3; ++k) {
        auto g = f->neighbor(k);
        if (g->info() != -1) continue;
        if (cdt.is_constrained({f, k})) {
          next.push_back(g);
        } else {
          g->info() = depth;
          level.push_back(g);
        }
      }
    }
    for (auto g : next)
      if (g->info() == -1) g->info() = depth + 1, level.push_back(g);
    next.clear();
  }
  const size_t before = out.size();
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if (f->info() == 1) out.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  // A vertex on another edge splits it: still n - 2 triangles only when none did.
  return out.size() - before == points.size() - 2;
}

bool on_segment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return cross(b - a, p - a) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

bool segments_meet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  int o1 = sgn(cross(b - a, c - a)), o2 = sgn(cross(b - a, d - a));
  int o3 = sgn(cross(d - c, a - c)), o4 = sgn(cross(d - c, b - c));
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

}  // namespace

bool is_simple_ring(const std::vector<Vec2>& ring) {
  if (ring.size() < 3) return false;
  if (auto integers = exact_doubles(ring)) return simple<CGAL::Epick>(kernel_points<CGAL::Epick>(ring, &*integers));
  return simple<CGAL::Epeck>(kernel_points<CGAL::Epeck>(ring, nullptr));
}

namespace {

constexpr size_t kPairwiseLimit = 4096;

// Where the constrained triangulation found the ring not simple: the edge it stopped at, or the
// vertex that split another edge, tested exactly against every edge (O(n)).
template <class K>
std::optional<std::pair<size_t, size_t>> locate_reduced(const std::vector<Vec2>& ring, const std::vector<typename K::Point_2>& points) {
  const size_t n = ring.size();
  auto consecutive = [n](size_t i, size_t j) { return (i + 1) % n == j || (j + 1) % n == i || i == j; };
  auto meets = [&](size_t i, size_t j) {
    return !consecutive(i, j) && segments_meet(ring[i], ring[(i + 1) % n], ring[j], ring[(j + 1) % n]);
  };
  auto first_meeting = [&](size_t i) -> std::optional<std::pair<size_t, size_t>> {
    for (size_t j = 0; j < n; ++j)
      if (meets(i, j)) return std::pair(std::min(i, j), std::max(i, j));
    return std::nullopt;
  };
  // Past the targeted searches (a spike beside a touch can stop the triangulation at an edge
  // that meets only its neighbours), every pair: on rings small enough for it.
  auto any_meeting = [&]() -> std::optional<std::pair<size_t, size_t>> {
    if (n > kPairwiseLimit) return std::nullopt;
    for (size_t i = 0; i < n; ++i)
      if (auto pair = first_meeting(i)) return pair;
    return std::nullopt;
  };
  RingTriangulation<K> t;
  constrain(points, t);
  if (t.crossing_edge) {
    const size_t i = *t.crossing_edge;
    for (size_t k : {i, (i + n - 1) % n, (i + 1) % n})
      if (auto pair = first_meeting(k)) return pair;
    return any_meeting();
  }
  if (t.repeated_vertex) {  // two edges leave the same point
    std::vector<size_t> order(n);
    for (size_t i = 0; i < n; ++i) order[i] = i;
    auto less = [&](size_t a, size_t b) { return ring[a].x != ring[b].x ? ring[a].x < ring[b].x : ring[a].y < ring[b].y; };
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return less(a, b) || (!less(b, a) && a < b); });
    for (size_t k = 0; k + 1 < n; ++k)
      if (ring[order[k]] == ring[order[k + 1]] && meets(order[k], order[k + 1])) return std::pair(order[k], order[k + 1]);
    return any_meeting();
  }
  // A vertex inside another edge: a constrained edge between vertices that are no neighbours.
  for (auto e = t.cdt.finite_edges_begin(); e != t.cdt.finite_edges_end(); ++e) {
    if (!t.cdt.is_constrained(*e)) continue;
    const size_t a = e->first->vertex(t.cdt.cw(e->second))->info(), b = e->first->vertex(t.cdt.ccw(e->second))->info();
    if (consecutive(a, b) && a != b) continue;
    for (size_t k : {a, b})
      if (auto pair = first_meeting(k)) return pair;
  }
  return any_meeting();
}

// A vertex written twice in a row makes an edge of length zero; the edges on either side of it
// are neighbours still. So the search runs on the ring without the repeats, and a kept vertex's
// edge is the original edge leaving the last copy of it.
template <class K>
std::optional<std::pair<size_t, size_t>> locate(const std::vector<Vec2>& ring, const std::vector<typename K::Point_2>& points) {
  const size_t n = ring.size();
  std::vector<Vec2> reduced;
  std::vector<typename K::Point_2> reduced_points;
  std::vector<size_t> original;
  for (size_t i = 0; i < n; ++i) {
    if (ring[i] == ring[(i + 1) % n]) continue;  // the next copy carries this edge
    reduced.push_back(ring[i]);
    reduced_points.push_back(points[i]);
    original.push_back(i);
  }
  if (reduced.size() < 3) return std::nullopt;
  const auto found = locate_reduced<K>(reduced, reduced_points);
  if (!found) return std::nullopt;
  const size_t a = original[found->first], b = original[found->second];
  return std::pair(std::min(a, b), std::max(a, b));
}

}  // namespace

std::optional<std::pair<size_t, size_t>> meeting_edges(const std::vector<Vec2>& ring) {
  if (ring.size() < 3) return std::nullopt;
  if (auto integers = exact_doubles(ring)) return locate<CGAL::Epick>(ring, kernel_points<CGAL::Epick>(ring, &*integers));
  return locate<CGAL::Epeck>(ring, kernel_points<CGAL::Epeck>(ring, nullptr));
}

bool triangulate_simple_ring(const std::vector<Vec2>& ring, std::vector<std::array<uint32_t, 3>>& out) {
  if (ring.size() < 3) return false;
  if (auto integers = exact_doubles(ring)) {
    auto points = kernel_points<CGAL::Epick>(ring, &*integers);
    return simple<CGAL::Epick>(points) && triangulate<CGAL::Epick>(points, out);
  }
  auto points = kernel_points<CGAL::Epeck>(ring, nullptr);
  return simple<CGAL::Epeck>(points) && triangulate<CGAL::Epeck>(points, out);
}

}  // namespace apart
