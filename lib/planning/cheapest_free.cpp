#include "planning/cheapest_free.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

namespace apart {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct CheapestFree::Impl {
  using Point = bg::model::point<double, 3, bg::cs::cartesian>;
  using Value = std::pair<Point, size_t>;
  struct Group {  // the free parts of one tool
    std::string tool;
    std::set<size_t> parts;
    bgi::rtree<Value, bgi::rstar<16>> near;  // costa only
  };
  const Problem& problem;
  bool costa;
  std::vector<Group> groups;
  std::vector<size_t> group_of;  // per part
  Point point_of(size_t part) const {
    const auto& p = problem.points()[part];
    return Point(p[0], p[1], p[2]);
  }
};

CheapestFree::CheapestFree(const Problem& problem) : impl_(std::make_unique<Impl>(Impl{problem, false, {}, {}})) {
  if (problem.direction_matters()) throw std::invalid_argument("CheapestFree: the cost depends on the direction");
  impl_->costa = problem.objective().kind == ObjectiveKind::costa;
  std::map<std::string, size_t> index;
  for (size_t p = 0; p < problem.part_count(); ++p) {
    const std::string& tool = problem.tools()[p];
    auto [it, added] = index.emplace(tool, impl_->groups.size());
    if (added) impl_->groups.emplace_back().tool = tool;
    impl_->group_of.push_back(it->second);
  }
}

CheapestFree::~CheapestFree() = default;

void CheapestFree::add(size_t part) {
  Impl::Group& g = impl_->groups[impl_->group_of[part]];
  if (g.parts.insert(part).second && impl_->costa) g.near.insert({impl_->point_of(part), part});
}

void CheapestFree::remove(size_t part) {
  Impl::Group& g = impl_->groups[impl_->group_of[part]];
  if (g.parts.erase(part) && impl_->costa) g.near.remove(Impl::Value{impl_->point_of(part), part});
}

std::optional<size_t> CheapestFree::cheapest(const std::optional<StepChoice>& previous) const {
  const Problem& problem = impl_->problem;
  std::optional<std::pair<double, size_t>> best;  // the plain loop's pick: least cost, then lowest part
  auto consider = [&](size_t p) {
    const double cost = problem.step_cost(previous, {p, 0});  // the cell: no part of these costs
    if (!best || cost < best->first || (cost == best->first && p < best->second)) best = {cost, p};
  };
  const std::array<double, 3> from = previous ? problem.step_point(*previous) : problem.objective().start;
  const Impl::Point origin(from[0], from[1], from[2]);
  const std::string& before = problem.tool_before(previous);
  for (const Impl::Group& g : impl_->groups) {
    if (g.parts.empty()) continue;
    if (!impl_->costa) {  // one cost for the whole group: its lowest part
      consider(*g.parts.begin());
      continue;
    }
    // Nearest first. A part further on lies at a squared distance (as the R-tree computes it) of
    // at least this one's, so its travel, as step_cost computes it, is at least sqrt of that
    // less a few rounding errors (1e-12 is far more); once that plus the group's tool change
    // exceeds the best cost, no part further on can cost as little or tie.
    // The R-tree gives the k nearest at once (a query for all of them visits every node), so k
    // starts at 8 and doubles while the k-th could still cost as little as the best.
    const double penalty = g.tool != before ? problem.objective().tool_change_penalty : 0.0;
    for (size_t k = 8;; k *= 2) {
      bool settled = false;
      size_t seen = 0;
      for (auto it = g.near.qbegin(bgi::nearest(origin, static_cast<unsigned>(k))); it != g.near.qend(); ++it, ++seen) {
        const double least = std::sqrt(bg::comparable_distance(origin, it->first)) * (1 - 1e-12);
        if (best && least + penalty > best->first) {
          settled = true;
          break;
        }
        consider(it->second);
      }
      if (settled || seen < k) break;  // the rest costs more, or there is no rest
    }
  }
  if (!best) return std::nullopt;
  return best->second;
}

}  // namespace apart
