#include "geometry/mesh_blocking.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace apart {
namespace {

// One boundary face projected along d: 2D polygon (a triangle in 3D, a segment in 2D given as its
// two ends with y = 0), the exact heights at its corners, and a conservative box in doubles.
struct ProjectedFace {
  std::vector<Vec2> corners;  // counter-clockwise in 3D
  std::vector<Rational> heights;
  double lo[2], hi[2], hmin, hmax;
};

struct PartFaces {
  std::vector<ProjectedFace> entry, exit;  // sorted by lo[0]
};

double down(const Rational& r) { return std::nextafter(to_double(r), -std::numeric_limits<double>::infinity()); }
double up(const Rational& r) { return std::nextafter(to_double(r), std::numeric_limits<double>::infinity()); }

void finish_box(ProjectedFace& f) {
  f.lo[0] = f.lo[1] = f.hmin = std::numeric_limits<double>::infinity();
  f.hi[0] = f.hi[1] = f.hmax = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < f.corners.size(); ++k) {
    f.lo[0] = std::min(f.lo[0], down(f.corners[k].x)), f.hi[0] = std::max(f.hi[0], up(f.corners[k].x));
    f.lo[1] = std::min(f.lo[1], down(f.corners[k].y)), f.hi[1] = std::max(f.hi[1], up(f.corners[k].y));
    f.hmin = std::min(f.hmin, down(f.heights[k])), f.hmax = std::max(f.hmax, up(f.heights[k]));
  }
}

// Clips a convex polygon (with an affine height carried along) to the closed half-plane left of p->q.
struct Vertex {
  Vec2 at;
  Rational f;  // height difference h_a - h_b at this point
};
std::vector<Vertex> clip(const std::vector<Vertex>& poly, const Vec2& p, const Vec2& q) {
  std::vector<Vertex> out;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vertex &s = poly[i], &t = poly[(i + 1) % poly.size()];
    Rational ss = cross(q - p, s.at - p), st = cross(q - p, t.at - p);
    if (ss >= 0) out.push_back(s);
    if ((ss > 0 && st < 0) || (ss < 0 && st > 0)) {
      Rational w = ss / (ss - st);
      out.push_back({{s.at.x + w * (t.at.x - s.at.x), s.at.y + w * (t.at.y - s.at.y)}, s.f + w * (t.f - s.f)});
    }
  }
  return out;
}

// Height of a projected triangle's plane at a 2D point (barycentric, exact).
Rational height_at(const ProjectedFace& face, const Vec2& at) {
  const Vec2 &a = face.corners[0], &b = face.corners[1], &c = face.corners[2];
  Rational det = cross(b - a, c - a);
  Rational wb = cross(at - a, c - a) / det, wc = cross(b - a, at - a) / det;
  return face.heights[0] + wb * (face.heights[1] - face.heights[0]) + wc * (face.heights[2] - face.heights[0]);
}

enum class Witness { none, global, local };

// Entry face a of the obstacle against exit face b of the moving part.
Witness witness_3(const ProjectedFace& a, const ProjectedFace& b) {
  // Overlap of the two triangles, carrying f = h_a - h_b, starting from b's corners.
  std::vector<Vertex> poly;
  for (size_t k = 0; k < 3; ++k) poly.push_back({b.corners[k], height_at(a, b.corners[k]) - b.heights[k]});
  for (size_t k = 0; k < 3 && poly.size() >= 3; ++k) poly = clip(poly, a.corners[k], a.corners[(k + 1) % 3]);
  if (poly.size() < 3) return Witness::none;
  Rational area = 0;
  for (size_t i = 0; i < poly.size(); ++i) area += cross(poly[i].at, poly[(i + 1) % poly.size()].at);
  if (area <= 0) return Witness::none;  // interiors do not overlap
  Rational fmax = poly[0].f, fmin = poly[0].f;
  for (const Vertex& v : poly) fmax = std::max(fmax, v.f), fmin = std::min(fmin, v.f);
  if (fmax == 0 && fmin == 0) return Witness::local;  // coplanar faces in contact
  if (fmax > 0) return fmin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

// 2D: segments on the projection line (x only).
Witness witness_2(const ProjectedFace& a, const ProjectedFace& b) {
  auto ends = [](const ProjectedFace& f) {
    return f.corners[0].x < f.corners[1].x ? std::pair{0, 1} : std::pair{1, 0};
  };
  auto [a0, a1] = ends(a);
  auto [b0, b1] = ends(b);
  Rational lo = std::max(a.corners[a0].x, b.corners[b0].x), hi = std::min(a.corners[a1].x, b.corners[b1].x);
  if (!(lo < hi)) return Witness::none;
  auto height = [](const ProjectedFace& f, const Rational& x) -> Rational {
    const Rational &x0 = f.corners[0].x, &x1 = f.corners[1].x;
    return f.heights[0] + (x - x0) / (x1 - x0) * (f.heights[1] - f.heights[0]);
  };
  Rational f_lo = height(a, lo) - height(b, lo), f_hi = height(a, hi) - height(b, hi);
  Rational fmax = std::max(f_lo, f_hi), fmin = std::min(f_lo, f_hi);
  if (fmax == 0 && fmin == 0) return Witness::local;
  if (fmax > 0) return fmin <= 0 ? Witness::local : Witness::global;
  return Witness::none;
}

}  // namespace

struct DirectionProjection::Impl {
  int dimension;
  std::vector<PartFaces> parts;

  Witness strongest(size_t obstacle, size_t moving, bool want_local) const {
    const auto& entries = parts[obstacle].entry;
    const auto& exits = parts[moving].exit;
    Witness best = Witness::none;
    // Entries sorted by lo[0]: for each exit face, scan entries until they start past its box.
    for (const ProjectedFace& b : exits) {
      for (auto it = entries.begin(); it != entries.end() && it->lo[0] <= b.hi[0]; ++it) {
        const ProjectedFace& a = *it;
        if (a.hi[0] < b.lo[0]) continue;
        if (dimension == 3 && (a.hi[1] < b.lo[1] || b.hi[1] < a.lo[1])) continue;
        if (a.hmax < b.hmin) continue;  // a entirely behind b
        Witness w = dimension == 3 ? witness_3(a, b) : witness_2(a, b);
        if (w == Witness::local) return w;
        if (w == Witness::global) {
          best = w;
          if (!want_local) return w;
        }
      }
    }
    return best;
  }
};

DirectionProjection::DirectionProjection(const Assembly& assembly, const Vec3& d) : impl_(std::make_unique<Impl>()) {
  impl_->dimension = assembly.dimension;
  // Orthogonal rational basis (u, v, d): coordinates (p.u, p.v) on the projection plane, height p.d.
  Vec3 axis = d.x == 0 ? Vec3{1, 0, 0} : Vec3{0, 0, 1};
  if (is_zero(cross(d, axis))) axis = {0, 1, 0};
  Vec3 u = assembly.dimension == 3 ? cross(d, axis) : Vec3{-d.y, d.x, 0};
  Vec3 v = cross(d, u);
  for (const Part& part : assembly.parts) {
    PartFaces faces;
    auto add = [&](ProjectedFace face, const Rational& facing) {
      finish_box(face);
      (facing < 0 ? faces.entry : faces.exit).push_back(std::move(face));
    };
    if (assembly.dimension == 3) {
      for (const TriangleMesh& mesh : part.placed_solids)
        for (const auto& t : mesh.triangles) {
          const Vec3 &p = mesh.vertices[t[0]], &q = mesh.vertices[t[1]], &r = mesh.vertices[t[2]];
          Rational facing = dot(cross(q - p, r - p), d);
          if (facing == 0) continue;  // contains d: a sliding face never witnesses
          ProjectedFace face;
          for (const Vec3* c : {&p, &q, &r}) {
            face.corners.push_back({dot(*c, u), dot(*c, v)});
            face.heights.push_back(dot(*c, d));
          }
          if (cross(face.corners[1] - face.corners[0], face.corners[2] - face.corners[0]) < 0) {
            std::swap(face.corners[1], face.corners[2]);
            std::swap(face.heights[1], face.heights[2]);
          }
          add(std::move(face), facing);
        }
    } else {
      for (const Polygon2& polygon : part.placed_polygons)
        for (size_t k = 0; k < polygon.vertices.size(); ++k) {
          const Vec2 &p = polygon.vertices[k], &q = polygon.vertices[(k + 1) % polygon.vertices.size()];
          Vec3 normal{q.y - p.y, p.x - q.x, 0};  // outward for a counter-clockwise polygon
          Rational facing = dot(normal, d);
          if (facing == 0) continue;
          ProjectedFace face;
          for (const Vec2* c : {&p, &q}) {
            Vec3 c3{c->x, c->y, 0};
            face.corners.push_back({dot(c3, u), 0});
            face.heights.push_back(dot(c3, d));
          }
          add(std::move(face), facing);
        }
    }
    for (auto* list : {&faces.entry, &faces.exit})
      std::sort(list->begin(), list->end(), [](const ProjectedFace& a, const ProjectedFace& b) { return a.lo[0] < b.lo[0]; });
    impl_->parts.push_back(std::move(faces));
  }
}

DirectionProjection::~DirectionProjection() = default;
DirectionProjection::DirectionProjection(DirectionProjection&&) noexcept = default;

bool DirectionProjection::blocks(size_t obstacle, size_t moving) const {
  return impl_->strongest(obstacle, moving, false) != Witness::none;
}

bool DirectionProjection::blocks_locally(size_t obstacle, size_t moving) const {
  return impl_->strongest(obstacle, moving, true) == Witness::local;
}

}  // namespace apart
