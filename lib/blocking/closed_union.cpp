#include "blocking/closed_union.h"

#include <algorithm>
#include <array>

namespace apart {
namespace {

using Z = mpz_class;
using V2 = std::array<Z, 2>;

Z dot3(const IntegerVector& a, const std::array<Z, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Z cross2(const V2& a, const V2& b) { return a[0] * b[1] - a[1] * b[0]; }
Z dot2(const V2& a, const V2& b) { return a[0] * b[0] + a[1] * b[1]; }
bool upper(const V2& a) { return sgn(a[1]) > 0 || (sgn(a[1]) == 0 && sgn(a[0]) > 0); }
// Counter-clockwise angle order from the positive first axis.
bool before(const V2& a, const V2& b) {
  if (upper(a) != upper(b)) return upper(a);
  return sgn(cross2(a, b)) > 0;
}
bool same_direction(const V2& a, const V2& b) { return sgn(cross2(a, b)) == 0 && sgn(dot2(a, b)) > 0; }

}  // namespace

bool inside_union_of_closed_cones(const IntegerVector& d, const std::vector<std::vector<IntegerVector>>& cones) {
  // The plane orthogonal to d: u = d x e for the axis e where d is smallest, v = d x u.
  size_t k = 0;
  for (size_t c = 1; c < 3; ++c)
    if (abs(d[c]) < abs(d[k])) k = c;
  std::array<Z, 3> e{0, 0, 0};
  e[k] = 1;
  const std::array<Z, 3> u{d[1] * e[2] - d[2] * e[1], d[2] * e[0] - d[0] * e[2], d[0] * e[1] - d[1] * e[0]};
  const std::array<Z, 3> v{d[1] * u[2] - d[2] * u[1], d[2] * u[0] - d[0] * u[2], d[0] * u[1] - d[1] * u[0]};
  // Each cone's sector around d: {w : h.w <= 0} for the normals h active at d, projected.
  std::vector<std::vector<V2>> sectors;
  std::vector<V2> events;
  for (const auto& cone : cones) {
    std::vector<V2> active;
    for (const IntegerVector& n : cone)
      if (sgn(n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) == 0) active.push_back({dot3(n, u), dot3(n, v)});
    if (active.empty()) return true;  // d inside this cone
    for (const V2& h : active) {
      events.push_back({-h[1], h[0]});
      events.push_back({h[1], -h[0]});
    }
    sectors.push_back(std::move(active));
  }
  auto covered = [&](const V2& w) {
    return std::any_of(sectors.begin(), sectors.end(), [&](const std::vector<V2>& s) {
      return std::all_of(s.begin(), s.end(), [&](const V2& h) { return sgn(dot2(h, w)) <= 0; });
    });
  };
  std::sort(events.begin(), events.end(), before);
  events.erase(std::unique(events.begin(), events.end(), same_direction), events.end());
  if (events.size() < 2) return false;
  // Every event direction, and one direction strictly inside each gap between consecutive ones.
  for (size_t i = 0; i < events.size(); ++i) {
    const V2 &a = events[i], &b = events[(i + 1) % events.size()];
    if (!covered(a)) return false;
    const int turn = sgn(cross2(a, b));
    V2 between;
    if (turn > 0) between = {a[0] + b[0], a[1] + b[1]};
    else if (turn < 0) between = {-(a[0] + b[0]), -(a[1] + b[1])};
    else between = {-a[1], a[0]};  // a half turn
    if (!covered(between)) return false;
  }
  return true;
}

}  // namespace apart
