#include "geometry/merge_convex_pieces.h"

#include "geometry/blocking_cone.h"

#include <algorithm>
#include <array>
#include <cstdint>

namespace apart {
namespace {

bool meet(const Box3& a, const Box3& b) {  // closed boxes: touching pieces meet
  for (int c = 0; c < 3; ++c)
    if (a.max[c] < b.min[c] || b.max[c] < a.min[c]) return false;
  return true;
}

using Small = std::array<int64_t, 3>;

// A piece as its hull: vertices, outward facet planes (one per triangle: n.x <= offset), volume.
struct Hulled {
  std::vector<Vec3> vertices;
  Rational volume;  // six times
  Box3 box;
  std::vector<Vec3> normals;
  std::vector<Rational> offsets;
  // The same over the piece's integer form where it has one (integer_piece): coordinates below
  // 2^26, so normals below 2^55 and offsets below 2^83.
  IntegerPiece integers;
  std::vector<Small> small_normals;
  std::vector<__int128> small_offsets;
};

Hulled hulled(const std::vector<Vec3>& points) {
  const TriangleMesh hull = convex_hull_mesh(points);
  Hulled h{hull.vertices, six_signed_volume(hull), bounding_box(hull), {}, {}, integer_piece(ConvexPiece{hull.vertices}), {}, {}};
  for (const auto& t : hull.triangles) {
    const Vec3 &a = hull.vertices[t[0]], &b = hull.vertices[t[1]], &c = hull.vertices[t[2]];
    h.normals.push_back(cross(b - a, c - a));
    h.offsets.push_back(dot(h.normals.back(), a));
    if (h.integers.denominator == 0) continue;
    const Small &ia = h.integers.points[t[0]], &ib = h.integers.points[t[1]], &ic = h.integers.points[t[2]];
    const Small u{ib[0] - ia[0], ib[1] - ia[1], ib[2] - ia[2]}, v{ic[0] - ia[0], ic[1] - ia[1], ic[2] - ia[2]};
    const Small n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    h.small_normals.push_back(n);
    h.small_offsets.push_back(__int128(n[0]) * ia[0] + __int128(n[1]) * ia[1] + __int128(n[2]) * ia[2]);
  }
  return h;
}

bool same_direction(const Small& a, const Small& b) {
  const __int128 x = __int128(a[1]) * b[2] - __int128(a[2]) * b[1], y = __int128(a[2]) * b[0] - __int128(a[0]) * b[2],
                 z = __int128(a[0]) * b[1] - __int128(a[1]) * b[0];
  return x == 0 && y == 0 && z == 0 && __int128(a[0]) * b[0] + __int128(a[1]) * b[1] + __int128(a[2]) * b[2] > 0;
}
bool same_direction(const Vec3& a, const Vec3& b) { return cross(a, b) == Vec3{0, 0, 0} && dot(a, b) > 0; }

// Where p u q is convex, the plane between them cuts it into p and q: they share a facet on it,
// and every other facet plane of p holds q (and the other way round). So q's vertices outside
// two different facet planes of p rule the merge out: a cheap necessary test before the hulls.
template <class Normal, class Outside>
bool outside_at_most_one_plane(const std::vector<Normal>& normals, size_t vertices, Outside outside) {
  const Normal* first = nullptr;
  for (size_t f = 0; f < normals.size(); ++f)
    for (size_t v = 0; v < vertices; ++v)
      if (outside(f, v)) {
        if (!first) first = &normals[f];
        else if (!same_direction(*first, normals[f])) return false;
        break;
      }
  return true;
}

bool may_be_convex_union(const Hulled& p, const Hulled& q) {
  if (p.integers.denominator != 0 && p.integers.denominator == q.integers.denominator)
    return outside_at_most_one_plane(p.small_normals, q.vertices.size(), [&](size_t f, size_t v) {
      const Small &n = p.small_normals[f], &x = q.integers.points[v];
      return __int128(n[0]) * x[0] + __int128(n[1]) * x[1] + __int128(n[2]) * x[2] > p.small_offsets[f];
    });
  return outside_at_most_one_plane(p.normals, q.vertices.size(),
                                   [&](size_t f, size_t v) { return dot(p.normals[f], q.vertices[v]) > p.offsets[f]; });
}

}  // namespace

std::vector<ConvexPiece> merge_convex_pieces(std::vector<ConvexPiece> pieces, int dimension) {
  if (dimension != 3 || pieces.size() < 2) return pieces;
  std::vector<Hulled> kept;
  kept.reserve(pieces.size());
  for (const ConvexPiece& p : pieces) kept.push_back(hulled(p.vertices));
  std::vector<bool> gone(kept.size(), false);
  for (size_t i = 0; i < kept.size(); ++i) {
    if (gone[i]) continue;
    // After a merge the grown piece may now join a piece it skipped before: scan again.
    for (bool grew = true; grew;) {
      grew = false;
      for (size_t j = i + 1; j < kept.size(); ++j) {
        if (gone[j] || !meet(kept[i].box, kept[j].box) || !may_be_convex_union(kept[i], kept[j]) ||
            !may_be_convex_union(kept[j], kept[i]))
          continue;
        if (blocking_cone_3(ConvexPiece{kept[i].vertices}, ConvexPiece{kept[j].vertices}).relation != PieceRelation::touching) continue;
        std::vector<Vec3> both = kept[i].vertices;
        both.insert(both.end(), kept[j].vertices.begin(), kept[j].vertices.end());
        Hulled merged = hulled(both);
        if (merged.volume != kept[i].volume + kept[j].volume) continue;
        kept[i] = std::move(merged);
        gone[j] = true;
        grew = true;
      }
    }
  }
  std::vector<ConvexPiece> out;
  for (size_t i = 0; i < kept.size(); ++i)
    if (!gone[i]) out.push_back({std::move(kept[i].vertices)});
  return out;
}

}  // namespace apart
