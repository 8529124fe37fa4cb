// mwp and pie: Srinivasan & Gadh 2000's selective disassembly by wave propagation behind the
// common solver interface. They minimise the number of removals by their own rules, whatever the
// problem's objective (the plan is still costed by it), and prove nothing: a plan, not a bound.
#include "planning/fastener_insertion.h"
#include "planning/search_clock.h"
#include "planning/solvers.h"
#include "planning/wave_propagation.h"

#include <bit>
#include <stdexcept>

namespace apart {
namespace {

class WaveSolver : public Solver {
 public:
  WaveSolver(WaveAlgorithm algorithm, const Params& params) : algorithm_(algorithm), params_(params) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    const bool pie = algorithm_ == WaveAlgorithm::pie;
    SearchClock clock(options, pie ? "pie" : "mwp");
    SolveResult result;
    // The waves run over the components without the fasteners (section 4); complete disassembly
    // makes every part that is not fixed a target.
    const Mask components = problem.all() - problem.fasteners();
    const std::vector<size_t> targets = parts_of(problem.targets() & components);
    InfluenceGraph graph = influence_graph(problem, components);
    Waves waves = propagate_waves(graph, targets);
    WaveOptions o;
    o.algorithm = algorithm_;
    o.max_time_step = pie ? 0 : static_cast<int>(params_.integer("max_time_step"));
    o.stop_at_bound = params_.boolean("stop_at_bound");
    o.max_events = options.budget.nodes;
    o.max_seconds = options.budget.seconds;
    o.trace = options.trace;
    WaveResult waved = wave_search(graph, waves, problem.part_names(), o);

    Stats& st = result.stats;
    st.nodes_expanded = waved.events.size();
    st.counters["events"] = static_cast<double>(waved.events.size());
    st.counters["time_steps"] = waved.time_steps;
    st.counters["n_s"] = static_cast<double>(waved.sequence.size());
    if (pie) {
      double phi[3] = {0, 0, 0};
      for (const WaveEvent& e : waved.events)
        phi[e.kind == WaveEvent::Kind::phi1 ? 0 : e.kind == WaveEvent::Kind::phi2 ? 1 : 2] += 1;
      st.counters["phi1"] = phi[0], st.counters["phi2"] = phi[1], st.counters["phi3"] = phi[2];
    }
    if (waved.stopped_by == "event limit") st.stopped_by = StopReason::node_limit;
    if (waved.stopped_by == "time limit") st.stopped_by = StopReason::time_limit;

    bool have = !waved.sequence.empty() || targets.empty();
    if (have) {
      std::vector<size_t> order = waved.sequence;
      for (size_t f : parts_of(problem.targets() & problem.fasteners())) order.push_back(f);
      std::string why;
      auto steps = insert_fasteners(problem, order, why);
      if (steps) {
        result.plan = make_plan(problem, *steps);
        std::string invalid = validate_plan(problem, *result.plan);
        if (!invalid.empty()) throw std::logic_error("wave propagation made an invalid plan: " + invalid);
        st.solutions_found = 1;
        st.seconds_to_first = st.seconds_to_best = clock.seconds();
      } else if (options.trace) {
        *options.trace << "fasteners: " << why << "\n";
      }
    }
    st.seconds = clock.seconds();
    return result;
  }

 private:
  WaveAlgorithm algorithm_;
  Params params_;
};

ParamSpec stop_at_bound_param() {
  return {ParamSpec::Type::boolean, "stop_at_bound", "stop once S has no more removals than targets (plus one when none can leave)", 1, 0, 1};
}

}  // namespace

// Single-part removals (fasteners inserted after), fewest removals by the paper's rules.
static SolverCapabilities wave_capabilities() {
  return {.trace = true, .subassemblies = false, .connected = false, .selective = true, .minimises = {ObjectiveKind::removals}};
}

SolverInfo mwp_solver_info() {
  return {"mwp",
          "Srinivasan & Gadh 2000 multiple wave propagation: every intersection of target waves, by time step",
          {{ParamSpec::Type::integer, "max_time_step", "limiting time step T' (0: until the waves end)", 0, 0, 1e6}, stop_at_bound_param()},
          [](const Params& p) { return std::make_unique<WaveSolver>(WaveAlgorithm::mwp, p); },
          wave_capabilities()};
}

SolverInfo pie_solver_info() {
  return {"pie",
          "Srinivasan & Gadh 2000 priority intersection events: the phi-1, phi-2 and phi-3 events only",
          {stop_at_bound_param()},
          [](const Params& p) { return std::make_unique<WaveSolver>(WaveAlgorithm::pie, p); },
          wave_capabilities()};
}

}  // namespace apart
