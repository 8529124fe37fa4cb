#include "geometry/cone_merge.h"

#include "core/vector_order.h"

#include <map>
#include <utility>

namespace apart {
namespace {

Rational det(const Vec3& a, const Vec3& b, const Vec3& c) { return dot(a, cross(b, c)); }

// The cone counter-clockwise, or empty where it has no interior.
std::vector<Vec3> counter_clockwise(const std::vector<Vec3>& rays) {
  for (size_t k = 1; k + 1 < rays.size(); ++k) {
    const int turn = sgn(det(rays[0], rays[k], rays[k + 1]));
    if (turn > 0) return rays;
    if (turn < 0) return {rays.rbegin(), rays.rend()};
  }
  return {};
}

class Merger {
 public:
  Merger(size_t max_rays) : max_rays_(max_rays) {}

  size_t add(const std::vector<Vec3>& rays) {
    std::vector<size_t> ids;
    for (const Vec3& r : rays) ids.push_back(ray_id(r));
    polygons_.push_back(std::move(ids));
    alive_.push_back(true);
    const size_t p = polygons_.size() - 1;
    enter_edges(p);
    return p;
  }

  // Each polygon in turn absorbs every neighbour it can, its new edges included.
  size_t run() {
    size_t merges = 0;
    for (size_t p = 0; p < polygons_.size(); ++p) {
      bool merged = true;
      while (alive_[p] && merged) {
        merged = false;
        const std::vector<size_t>& ids = polygons_[p];
        for (size_t k = 0; k < ids.size() && !merged; ++k) {
          const size_t u = ids[k], v = ids[(k + 1) % ids.size()];
          const auto across = edges_.find({v, u});
          if (across == edges_.end() || across->second == p || !alive_[across->second]) continue;
          merged = try_merge(p, across->second, u, v);
          merges += merged;
        }
      }
    }
    return merges;
  }

  std::vector<std::vector<Vec3>> cones() const {
    std::vector<std::vector<Vec3>> out;
    for (size_t p = 0; p < polygons_.size(); ++p) {
      if (!alive_[p]) continue;
      std::vector<Vec3> rays;
      for (size_t id : polygons_[p]) rays.push_back(rays_[id]);
      out.push_back(std::move(rays));
    }
    return out;
  }

 private:
  size_t ray_id(const Vec3& r) {
    const auto [at, inserted] = ids_.emplace(r, rays_.size());
    if (inserted) rays_.push_back(r);
    return at->second;
  }

  void enter_edges(size_t p) {
    const std::vector<size_t>& ids = polygons_[p];
    for (size_t k = 0; k < ids.size(); ++k) edges_[{ids[k], ids[(k + 1) % ids.size()]}] = p;
  }
  void remove_edges(size_t p) {
    const std::vector<size_t>& ids = polygons_[p];
    for (size_t k = 0; k < ids.size(); ++k) {
      const auto at = edges_.find({ids[k], ids[(k + 1) % ids.size()]});
      if (at != edges_.end() && at->second == p) edges_.erase(at);
    }
  }

  // The ids of `polygon` from `from` forward to `to`, both included.
  static std::vector<size_t> walk(const std::vector<size_t>& polygon, size_t from, size_t to) {
    size_t k = 0;
    while (polygon[k] != from) ++k;
    std::vector<size_t> out;
    for (;; k = (k + 1) % polygon.size()) {
      out.push_back(polygon[k]);
      if (polygon[k] == to) return out;
    }
  }

  // P holds u -> v, Q holds v -> u: counter-clockwise both, so they lie on opposite sides of the
  // edge's plane. Their union is convex exactly when the turns at u and at v are not reflex.
  bool try_merge(size_t p, size_t q, size_t u, size_t v) {
    const std::vector<size_t> from_p = walk(polygons_[p], v, u), from_q = walk(polygons_[q], u, v);
    if (from_p.size() + from_q.size() - 2 > max_rays_) return false;
    const Vec3 &ru = rays_[u], &rv = rays_[v];
    const int at_u = sgn(det(rays_[from_p[from_p.size() - 2]], ru, rays_[from_q[1]]));
    const int at_v = sgn(det(rays_[from_q[from_q.size() - 2]], rv, rays_[from_p[1]]));
    if (at_u < 0 || at_v < 0) return false;
    std::vector<size_t> merged;
    for (size_t k = 0; k + 1 < from_p.size(); ++k)
      if (k != 0 || at_v > 0) merged.push_back(from_p[k]);  // v first: dropped where it is straight
    if (at_u > 0) merged.push_back(u);
    for (size_t k = 1; k + 1 < from_q.size(); ++k) merged.push_back(from_q[k]);
    if (merged.size() < 3) return false;
    // Pointed: every ray on the positive side of their sum.
    Vec3 sum{0, 0, 0};
    for (size_t id : merged) sum = sum + rays_[id];
    for (size_t id : merged)
      if (sgn(dot(sum, rays_[id])) <= 0) return false;
    remove_edges(p);
    remove_edges(q);
    alive_[q] = false;
    polygons_[q].clear();
    polygons_[p] = std::move(merged);
    enter_edges(p);
    return true;
  }

  size_t max_rays_;
  std::vector<Vec3> rays_;
  std::map<Vec3, size_t, Vec3Less> ids_;
  std::vector<std::vector<size_t>> polygons_;
  std::vector<bool> alive_;
  std::map<std::pair<size_t, size_t>, size_t> edges_;
};

}  // namespace

std::vector<std::vector<Vec3>> merge_adjacent_cones(const std::vector<std::vector<Vec3>>& cones, size_t max_rays, ConeMergeStats* stats) {
  Merger merger(max_rays);
  for (const std::vector<Vec3>& cone : cones)
    if (std::vector<Vec3> ccw = counter_clockwise(cone); !ccw.empty()) merger.add(ccw);
  const size_t merges = merger.run();
  std::vector<std::vector<Vec3>> out = merger.cones();
  if (stats) *stats = {cones.size(), out.size(), merges};
  return out;
}

}  // namespace apart
