// A plane through a face of one solid with that solid on one closed side and the other solid on
// the other: the two cannot interpenetrate (each lies in its vertices' convex hull). Decided on
// integers (every coordinate times the pair's common denominator), so exact; where they are too
// large for 128-bit products the answer is "not shown" and corefinement decides. Most touching
// pairs of a real assembly (boxes in a grid, a plate on a plate) are settled here in microseconds
// instead of a corefinement each (issue 37: 125,748 touching pairs of a 10,648-box grid).
#include "geometry/internal/solid_checks.h"

#include <array>
#include <vector>

namespace apart {
namespace {

using I = __int128;
using Point = std::array<I, 3>;

// The mesh's vertices times `denominator`, or nothing when one is 2^40 or more in magnitude
// (then differences stay below 2^41, a normal's coordinates below 2^83 and a signed distance,
// three products, below 2^126: exact in 128 bits).
bool scaled(const TriangleMesh& mesh, const mpz_class& denominator, std::vector<Point>& out) {
  static const mpz_class limit = mpz_class(1) << 40;
  for (const Vec3& v : mesh.vertices) {
    Point p;
    for (int k = 0; k < 3; ++k) {
      const Rational& c = v[k];
      const mpz_class z = c.get_num() * (denominator / c.get_den());
      if (abs(z) >= limit) return false;
      p[static_cast<size_t>(k)] = z.get_si();
    }
    out.push_back(p);
  }
  return true;
}

// Whether a face plane of `own` has every vertex of `own` on its inner side (<= 0) and every
// vertex of `other` on its outer side (>= 0).
bool a_face_separates(const TriangleMesh& own, const std::vector<Point>& own_points, const std::vector<Point>& other_points) {
  for (const auto& t : own.triangles) {
    const Point &p = own_points[t[0]], &q = own_points[t[1]], &r = own_points[t[2]];
    const Point u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const Point n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    auto side = [&](const Point& x) { return n[0] * (x[0] - p[0]) + n[1] * (x[1] - p[1]) + n[2] * (x[2] - p[2]); };
    bool separates = true;
    for (const Point& x : other_points)
      if (side(x) < 0) {
        separates = false;
        break;
      }
    for (size_t k = 0; k < own_points.size() && separates; ++k) separates = side(own_points[k]) <= 0;
    if (separates) return true;
  }
  return false;
}

}  // namespace

bool internal::separated_by_a_face_plane(const TriangleMesh& a, const TriangleMesh& b) {
  mpz_class denominator = 1;
  for (const TriangleMesh* mesh : {&a, &b})
    for (const Vec3& v : mesh->vertices)
      for (int k = 0; k < 3; ++k) mpz_lcm(denominator.get_mpz_t(), denominator.get_mpz_t(), v[k].get_den_mpz_t());
  std::vector<Point> pa, pb;
  if (!scaled(a, denominator, pa) || !scaled(b, denominator, pb)) return false;
  return a_face_separates(a, pa, pb) || a_face_separates(b, pb, pa);
}

}  // namespace apart
