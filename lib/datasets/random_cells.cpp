#include "datasets/random_cells.h"

#include "geometry/blocking_cone.h"

#include <algorithm>

namespace apart::datasets {
namespace {

struct HalfSpace {  // n.p <= c
  Vec3 n;
  Rational c;
};
using Cell = std::vector<HalfSpace>;

std::vector<Vec3> vertices_of(const Cell& cell) {
  std::vector<Vec3> points;
  for (size_t i = 0; i < cell.size(); ++i)
    for (size_t j = i + 1; j < cell.size(); ++j)
      for (size_t k = j + 1; k < cell.size(); ++k) {
        const Vec3 &a = cell[i].n, &b = cell[j].n, &c = cell[k].n;
        Rational det = dot(a, cross(b, c));
        if (det == 0) continue;
        // Cramer's rule for a.p = ci, b.p = cj, c.p = ck.
        Vec3 p = (Rational(1) / det) * (cell[i].c * cross(b, c) + cell[j].c * cross(c, a) + cell[k].c * cross(a, b));
        bool inside = std::all_of(cell.begin(), cell.end(), [&](const HalfSpace& h) { return dot(h.n, p) <= h.c; });
        if (inside && std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
      }
  return points;
}

bool full_dimensional(const std::vector<Vec3>& points) {
  for (size_t i = 1; i < points.size(); ++i)
    for (size_t j = i + 1; j < points.size(); ++j)
      for (size_t k = j + 1; k < points.size(); ++k)
        if (dot(points[i] - points[0], cross(points[j] - points[0], points[k] - points[0])) != 0) return true;
  return false;
}

}  // namespace

Vec3 random_direction(std::mt19937& rng, int range) {
  std::uniform_int_distribution<int> pick(-range, range);
  Vec3 d{0, 0, 0};
  while (is_zero(d)) d = {pick(rng), pick(rng), pick(rng)};
  return primitive(d);
}

Assembly random_assembly(std::mt19937& rng, const RandomAssemblyOptions& o) {
  const Rational size = 12;
  std::vector<Cell> cells = {{{{1, 0, 0}, size}, {{-1, 0, 0}, 0}, {{0, 1, 0}, size}, {{0, -1, 0}, 0},
                              {{0, 0, 1}, size}, {{0, 0, -1}, 0}}};
  std::uniform_int_distribution<int> small(-2, 2), axis(0, 2);
  int attempts = 0;
  while (static_cast<int>(cells.size()) < o.cells && attempts++ < 200) {
    size_t victim = std::uniform_int_distribution<size_t>(0, cells.size() - 1)(rng);
    std::vector<Vec3> corners = vertices_of(cells[victim]);
    Vec3 centre{0, 0, 0};
    for (const Vec3& p : corners) centre = centre + p;
    centre = (Rational(1) / Rational(static_cast<long>(corners.size()))) * centre;
    Vec3 n{0, 0, 0};
    if (o.axis_aligned) n[axis(rng)] = 1;
    while (is_zero(n)) n = {small(rng), small(rng), small(rng)};
    // Through a point near the centre, on a grid of halves, so coordinates stay small.
    Vec3 through = centre;
    for (int k = 0; k < 3; ++k) {
      Rational half(small(rng), 2);
      half.canonicalize();
      through[k] += half;
    }
    Rational c = dot(n, through);
    Cell below = cells[victim], above = cells[victim];
    below.push_back({n, c});
    above.push_back({Rational(-1) * n, -c});
    std::vector<Vec3> vb = vertices_of(below), va = vertices_of(above);
    if (vb.size() < 4 || va.size() < 4 || !full_dimensional(vb) || !full_dimensional(va)) continue;
    cells[victim] = below;
    cells.push_back(above);
  }
  Mat3 rotation = Mat3::identity();
  if (o.rotate) {
    std::uniform_int_distribution<int> q(-3, 3);
    Rational w = q(rng), x = q(rng), y = q(rng), z = q(rng);
    Rational n = w * w + x * x + y * y + z * z;
    if (n != 0)
      rotation.m = {{{(w * w + x * x - y * y - z * z) / n, 2 * (x * y - w * z) / n, 2 * (x * z + w * y) / n},
                     {2 * (x * y + w * z) / n, (w * w - x * x + y * y - z * z) / n, 2 * (y * z - w * x) / n},
                     {2 * (x * z - w * y) / n, 2 * (y * z + w * x) / n, (w * w - x * x - y * y + z * z) / n}}};
  }
  Assembly a;
  a.source = "random";
  int parts = std::min(o.parts, static_cast<int>(cells.size()));
  for (int p = 0; p < parts; ++p) {
    Part part;
    part.name = "p" + std::to_string(p);
    part.convex_pieces = true;
    a.parts.push_back(part);
  }
  // Every part gets one cell; the rest are dealt at random (non-convex, possibly disconnected parts).
  std::vector<size_t> owner(cells.size());
  for (size_t k = 0; k < cells.size(); ++k)
    owner[k] = k < static_cast<size_t>(parts) ? k : std::uniform_int_distribution<size_t>(0, static_cast<size_t>(parts) - 1)(rng);
  for (size_t k = 0; k < cells.size(); ++k) {
    std::vector<Vec3> corners = vertices_of(cells[k]);
    for (Vec3& p : corners) p = rotation * p;
    a.parts[owner[k]].solids.push_back(convex_hull_mesh(corners));
  }
  place_geometry(a);
  return a;
}

}  // namespace apart::datasets
