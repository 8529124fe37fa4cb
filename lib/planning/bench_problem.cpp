#include "planning/bench_problem.h"

#include <stdexcept>

namespace apart {
namespace {

Mask to_whole(const PartOfProblem& part, const Mask& own) {
  Mask out;
  for (size_t q : parts_of(own)) out.insert(part.parts[q]);
  return out;
}

}  // namespace

BenchProblem bench_problem(const Problem& whole, const Mask& group, size_t held) {
  if (group.count() < 2 || !group.has(held)) throw std::invalid_argument("bench_problem: a group of two or more parts, holding one of them");
  BenchProblem out;
  static_cast<PartOfProblem&>(out) = part_of_problem(whole, group, Mask::single(held));
  out.held = held;
  return out;
}

PartOfProblem part_of_problem(const Problem& whole, const Mask& group, const Mask& fixed) {
  if (!fixed.subset_of(group) || !group.subset_of(whole.all())) throw std::invalid_argument("part_of_problem: the fixed parts and the group must be parts of the whole");
  PartOfProblem out;
  out.parts = parts_of(group);
  std::vector<size_t> own(whole.part_count(), SIZE_MAX);  // the whole's index -> the bench's
  for (size_t i = 0; i < out.parts.size(); ++i) own[out.parts[i]] = i;
  const BlockingTable& table = whole.table();
  std::vector<std::string> names, tools;
  std::vector<std::array<double, 3>> points;
  for (size_t p : out.parts) {
    names.push_back(whole.part_names()[p]);
    tools.push_back(whole.tools()[p]);
    points.push_back(whole.points()[p]);
  }
  auto bench = std::make_shared<BlockingTable>(names, table.cells(), table.continuous());
  const size_t k = out.parts.size();
  std::vector<std::vector<uint32_t>> rows(2 * k);
  for (size_t c = 0; c < table.cell_count(); ++c) {
    for (size_t scope = 0; scope < 2; ++scope)
      for (size_t i = 0; i < k; ++i) {
        std::vector<uint32_t>& row = rows[scope * k + i];
        row.clear();
        table.for_each_blocker(out.parts[i], c, static_cast<Scope>(scope), [&](size_t q) {
          if (own[q] != SIZE_MAX) row.push_back(static_cast<uint32_t>(own[q]));  // increasing: `own` keeps the order
        });
      }
    bench->set_cell(c, rows);
  }
  bench->set_incidences(table.incidences());
  Mask targets, own_fixed;  // selective: the whole's targets in the group; else every part not fixed
  if (whole.selective())
    for (size_t q : parts_of((whole.targets() & group) - fixed)) targets.insert(own[q]);
  for (size_t q : parts_of(fixed)) own_fixed.insert(own[q]);
  out.problem = std::make_shared<Problem>(bench, whole.scope(), own_fixed, targets, whole.objective(), tools, points);
  if (whole.connected_required()) {
    std::vector<Mask> near(k);
    for (size_t i = 0; i < k; ++i)
      for (size_t q : parts_of(whole.neighbours()[out.parts[i]] & group)) near[i].insert(own[q]);
    out.problem->require_connected(std::move(near));
  }
  return out;
}

Plan plan_in_whole(const PartOfProblem& part, const Plan& plan) {
  Plan out = plan;
  for (PlanStep& s : out.steps) {
    s.part = part.parts[s.part];
    if (!s.moving.empty()) s.moving = to_whole(part, s.moving);
  }
  return out;
}

}  // namespace apart
