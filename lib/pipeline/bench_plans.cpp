#include "pipeline/bench_plans.h"

#include "pipeline/base_stage.h"
#include "pipeline/input_defaults.h"
#include "pipeline/plan_check.h"


namespace apart {
namespace {

// The part held on the bench: the group's largest by volume where the geometry is known, else its
// first; in a selective plan, the largest that is no target, where there is one.
size_t held_part(const LoadedProblem& loaded, Mask group) {
  const std::vector<std::string>& names = loaded.problem->part_names();
  if (loaded.problem->selective() && group - loaded.problem->targets()) group -= loaded.problem->targets();
  if (loaded.assembly) {  // the table's parts are the assembly's, in its order: checked by name
    const std::vector<Part>& parts = loaded.assembly->parts;
    const Part* largest = largest_part(*loaded.assembly, [&](size_t i) { return group.has(i) && i < names.size() && parts[i].name == names[i]; });
    if (largest) return static_cast<size_t>(largest - parts.data());
  }
  return group.first();
}

void bench_plans_of(const LoadedProblem& loaded, const std::vector<size_t>& to_whole, const Plan& plan,
                    const std::function<SolveResult(const Problem&)>& solve, const Reporter& report, bool may_drop_connected,
                    std::vector<BenchPlan>& out) {
  const Problem& whole = *loaded.problem;
  for (size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    if (step.moving.count() < 2) continue;
    Mask group;
    for (size_t q : parts_of(step.moving)) group.insert(to_whole[q]);
    const size_t held = held_part(loaded, group);
    if (whole.selective() && !((group & whole.targets()) - Mask::single(held))) continue;  // no target to reach in it
    BenchPlan b;
    b.after_step = k;
    b.bench = bench_problem(whole, group, held);
    report.message("bench", "step " + std::to_string(k + 1) + " takes out " + std::to_string(group.count()) + " parts together: planned apart on the bench, '" +
                                whole.part_names()[held] + "' held (its largest part)");
    b.result = solve(*b.bench.problem);
    // Single parts first: subassembly steps cost one trip for many parts, so where they are allowed
    // a search takes a screw out with its standoff on it; allowed only where single parts cannot do.
    if (allow_subassemblies_after_proof(*b.bench.problem, b.result)) b.result = solve(*b.bench.problem);
    if (may_drop_connected && drop_connected_without_plan(*b.bench.problem, b.result)) {
      report.message("bench", "no plan of the bench keeps every state connected: planned again without (as the product's plan would be)");
      b.result = solve(*b.bench.problem);
    }
    if (b.result.plan) {
      if (loaded.assembly)  // the mesh engine at the bench plan's directions, from the subassembly's parts
        certify_plan(*loaded.assembly, whole, plan_in_whole(b.bench, *b.result.plan), loaded.engine == Engine::meshes, &group);
      bench_plans_of(loaded, b.bench.parts, *b.result.plan, solve, report, may_drop_connected, b.benches);
    }
    out.push_back(std::move(b));
  }
}

}  // namespace

std::vector<BenchPlan> plan_benches(const LoadedProblem& loaded, const Plan& plan, const std::function<SolveResult(const Problem&)>& solve,
                                    const Reporter& report, bool may_drop_connected) {
  std::vector<BenchPlan> out;
  std::vector<size_t> identity(loaded.problem->part_count());
  for (size_t p = 0; p < identity.size(); ++p) identity[p] = p;
  bench_plans_of(loaded, identity, plan, solve, report, may_drop_connected, out);
  return out;
}

}  // namespace apart
