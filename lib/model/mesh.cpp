#include "model/mesh.h"

#include "model/integer_coordinates.h"
#include "model/polygon_triangulation.h"

#include <algorithm>
#include <map>
#include <unordered_map>
#include <optional>
#include <vector>

namespace apart {
namespace {

// Index of the coordinate to drop when projecting a planar polygon with normal n to 2D:
// the largest |component| keeps the projection non-degenerate.
int dominant_axis(const Vec3& n) {
  Rational ax = abs(n.x), ay = abs(n.y), az = abs(n.z);
  if (ax >= ay && ax >= az) return 0;
  if (ay >= az) return 1;
  return 2;
}

}  // namespace

bool triangulate_face(const std::vector<Vec3>& points, const std::vector<uint32_t>& face,
                      std::vector<std::array<uint32_t, 3>>& out) {
  if (face.size() < 3) return false;
  if (face.size() == 3) {
    out.push_back({face[0], face[1], face[2]});
    return true;
  }
  // Newell normal: exact for planar polygons, and non-zero for simple ones.
  Vec3 normal{0, 0, 0};
  for (size_t i = 0; i < face.size(); ++i) {
    const Vec3& p = points[face[i]];
    const Vec3& q = points[face[(i + 1) % face.size()]];
    normal.x += (p.y - q.y) * (p.z + q.z);
    normal.y += (p.z - q.z) * (p.x + q.x);
    normal.z += (p.x - q.x) * (p.y + q.y);
  }
  if (is_zero(normal)) return false;
  for (uint32_t v : face)
    if (dot(normal, points[v] - points[face[0]]) != 0) return false;  // not planar
  // Dropping the dominant axis maps the face's plane onto a coordinate plane one to one, so the
  // face is simple exactly when its projection is.
  const int drop = dominant_axis(normal);
  const int u = (drop + 1) % 3, w = (drop + 2) % 3;
  std::vector<Vec2> ring;
  ring.reserve(face.size());
  for (uint32_t v : face) ring.push_back({points[v][u], points[v][w]});
  std::vector<std::array<uint32_t, 3>> local;
  if (!triangulate_simple_ring(ring, local)) return false;
  // The triangles are counter-clockwise in (u, w); the face is when its normal points along +drop.
  const bool flip = sgn(normal[drop]) < 0;
  for (const auto& t : local)
    out.push_back(flip ? std::array{face[t[0]], face[t[2]], face[t[1]]} : std::array{face[t[0]], face[t[1]], face[t[2]]});
  return true;
}

bool triangulate_polygon(const Polygon2& polygon, std::vector<std::array<Vec2, 3>>& out) {
  std::vector<std::array<uint32_t, 3>> triangles;
  if (!triangulate_simple_ring(polygon.vertices, triangles)) return false;
  const bool flip = sgn(twice_signed_area(polygon)) < 0;
  const auto& v = polygon.vertices;
  for (const auto& t : triangles)
    out.push_back(flip ? std::array{v[t[0]], v[t[2]], v[t[1]]} : std::array{v[t[0]], v[t[1]], v[t[2]]});
  return true;
}

long reflex_corner(const Polygon2& polygon) {
  const auto& v = polygon.vertices;
  for (size_t i = 0; i < v.size(); ++i)
    if (cross(v[(i + 1) % v.size()] - v[i], v[(i + 2) % v.size()] - v[(i + 1) % v.size()]) < 0)
      return static_cast<long>((i + 1) % v.size());
  return -1;
}

namespace {

// A hash of an exact rational from its canonical numerator and denominator limbs: equal values
// hash equally (GMP keeps mpq canonical), so welding needs no ordered comparisons.
size_t hash_integer(mpz_srcptr z, size_t seed) {
  const size_t limbs = mpz_size(z);
  seed ^= static_cast<size_t>(mpz_sgn(z)) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
  for (size_t i = 0; i < limbs; ++i) seed ^= static_cast<size_t>(mpz_getlimbn(z, static_cast<mp_size_t>(i))) + 0x9e3779b97f4a7c15ULL + (seed << 6) + (seed >> 2);
  return seed;
}

struct Vec3Hash {
  size_t operator()(const Vec3& v) const {
    size_t seed = 0;
    for (int k = 0; k < 3; ++k) seed = hash_integer(mpq_denref(v[k].get_mpq_t()), hash_integer(mpq_numref(v[k].get_mpq_t()), seed));
    return seed;
  }
};

// Six times the signed volume the plain way, for coordinates without a small common denominator.
Rational six_signed_volume_rational(const TriangleMesh& mesh) {
  Rational sum = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    sum += dot(a, cross(b, c));
  }
  return sum;
}

void add_to(mpz_class& sum, __int128 value) {
  const bool negative = value < 0;
  unsigned __int128 magnitude = negative ? -static_cast<unsigned __int128>(value) : static_cast<unsigned __int128>(value);
  mpz_class part = static_cast<unsigned long>(magnitude >> 64);
  part <<= 64;
  part += static_cast<unsigned long>(magnitude & 0xFFFFFFFFFFFFFFFFull);
  if (negative) sum -= part;
  else sum += part;
}

// Coordinates below 2^40 keep each triple product below 2^123: it fits a 128-bit integer.
constexpr int kVolumeBits = 40;

}  // namespace

void weld_equal_vertices(TriangleMesh& mesh) {
  // Keyed by the index of each coordinate triple's first occurrence: no copies of rationals.
  const std::vector<Vec3>& v = mesh.vertices;
  auto hash = [&](uint32_t i) { return Vec3Hash()(v[i]); };
  auto equal = [&](uint32_t i, uint32_t j) { return v[i] == v[j]; };
  std::unordered_map<uint32_t, uint32_t, decltype(hash), decltype(equal)> index(v.size(), hash, equal);
  std::vector<uint32_t> remap(v.size()), kept;
  for (uint32_t i = 0; i < v.size(); ++i) {
    auto [it, inserted] = index.try_emplace(i, static_cast<uint32_t>(kept.size()));
    if (inserted) kept.push_back(i);
    remap[i] = it->second;
  }
  if (kept.size() == v.size()) return;
  std::vector<Vec3> welded;
  welded.reserve(kept.size());
  for (uint32_t i : kept) welded.push_back(std::move(mesh.vertices[i]));
  for (auto& t : mesh.triangles)
    for (auto& k : t) k = remap[k];
  mesh.vertices = std::move(welded);
}

// Exact either way: on integer coordinates (model/integer_coordinates.h) each triple product
// is a 128-bit integer, summed without overflow into a GMP integer and divided by D^3 once.
Rational six_signed_volume(const TriangleMesh& mesh) {
  std::optional<IntegerCoordinates> integers = integer_coordinates(mesh.vertices, kVolumeBits);
  if (!integers) return six_signed_volume_rational(mesh);
  const auto& p = integers->points;
  mpz_class sum = 0;
  __int128 partial = 0;
  for (const auto& t : mesh.triangles) {
    const auto &a = p[t[0]], &b = p[t[1]], &c = p[t[2]];
    __int128 term = 0;
    for (int k = 0; k < 3; ++k) {
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      term += static_cast<__int128>(a[k]) * (static_cast<__int128>(b[u]) * c[v] - static_cast<__int128>(b[v]) * c[u]);
    }
    __int128 next;
    if (__builtin_add_overflow(partial, term, &next)) {
      add_to(sum, partial);
      partial = term;
    } else {
      partial = next;
    }
  }
  add_to(sum, partial);
  const mpz_class& d = integers->denominator;
  Rational volume(sum, d * d * d);
  volume.canonicalize();
  return volume;
}

Rational twice_signed_area(const Polygon2& polygon) {
  Rational sum = 0;
  const auto& v = polygon.vertices;
  for (size_t i = 0; i < v.size(); ++i) sum += cross(v[i], v[(i + 1) % v.size()]);
  return sum;
}

Box3 bounding_box(const TriangleMesh& mesh) {
  Box3 box{mesh.vertices.at(0), mesh.vertices.at(0)};
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) {
      if (p[k] < box.min[k]) box.min[k] = p[k];
      if (p[k] > box.max[k]) box.max[k] = p[k];
    }
  return box;
}

Box3 polygon_box(const std::vector<Polygon2>& polygons) {
  const Vec2& first = polygons.at(0).vertices.at(0);
  Box3 box{{first.x, first.y, 0}, {first.x, first.y, 0}};
  for (const Polygon2& p : polygons)
    for (const Vec2& v : p.vertices) {
      box.min.x = std::min(box.min.x, v.x), box.max.x = std::max(box.max.x, v.x);
      box.min.y = std::min(box.min.y, v.y), box.max.y = std::max(box.max.y, v.y);
    }
  return box;
}

Box3 union_box(const Box3& a, const Box3& b) {
  Box3 u = a;
  for (int k = 0; k < 3; ++k) u.min[k] = std::min(u.min[k], b.min[k]), u.max[k] = std::max(u.max[k], b.max[k]);
  return u;
}

TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
  TriangleMesh mesh;
  for (int i = 0; i < 8; ++i)
    mesh.vertices.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  // Quads with outward normals, corners numbered by bits (x=1, y=2, z=4).
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    mesh.triangles.push_back({q[0], q[1], q[2]});
    mesh.triangles.push_back({q[0], q[2], q[3]});
  }
  return mesh;
}

}  // namespace apart
