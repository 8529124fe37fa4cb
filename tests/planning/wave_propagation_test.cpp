// Srinivasan & Gadh 2000 golden tests: every wave, event, sequence and count the paper states
// for its five examples (datasets/srinivasan2000), run through the same solvers a user calls.
#include "datasets/random_precedence.h"
#include "planning/precedence_problem.h"
#include "planning/plan_report.h"
#include "planning/solver.h"
#include "planning/wave_propagation.h"
#include "precedence/and_or.h"
#include "support/test_support.h"

#include <gtest/gtest.h>

#include <bit>
#include <iostream>

namespace apart {
namespace {

size_t index_of(const PrecedenceModel& m, const std::string& name) {
  const auto& names = m.table->part_names();
  return static_cast<size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

struct Example {
  PrecedenceModel model;
  Problem problem;
  std::vector<size_t> targets;
};

Example example(const std::string& file, const std::vector<std::string>& targets) {
  PrecedenceModel model = load_precedence(test::dataset("srinivasan2000/" + file + ".yaml"));
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  o.targets = targets;
  Problem problem = make_problem(model, o);
  std::vector<size_t> ts;
  for (const std::string& t : targets) ts.push_back(index_of(model, t));
  return {model, problem, ts};
}


std::string names(const Problem& p, const std::vector<size_t>& parts) {
  std::string out;
  for (size_t q : parts) out += (out.empty() ? "" : " ") + p.part_names()[q];
  return out;
}

// A precedence file's problem: fewest removals to take out `targets`.
Problem removals_problem(const std::string& file, const std::vector<std::string>& targets) {
  ProblemOptions o;
  o.objective.kind = ObjectiveKind::removals;
  o.targets = targets;
  return make_problem(load_precedence(file), o);
}

// The waves and the search, without fasteners, as the solvers run them.
struct WaveRun {
  InfluenceGraph graph;
  Waves waves;
  WaveResult result;
};
WaveRun run(const Example& e, WaveAlgorithm algorithm, bool stop_at_bound = true) {
  Mask components = e.problem.all() - e.problem.fasteners();
  WaveRun r{influence_graph(e.problem, components), {}, {}};
  r.waves = propagate_waves(r.graph, e.targets);
  WaveOptions o;
  o.algorithm = algorithm;
  o.stop_at_bound = stop_at_bound;
  r.result = wave_search(r.graph, r.waves, e.problem.part_names(), o);
  return r;
}

std::string level_text(const Problem& p, const std::vector<int>& level, int a) {
  std::vector<size_t> out;
  for (size_t i = 0; i < level.size(); ++i)
    if (level[i] == a) out.push_back(i);
  return names(p, out);
}

SolveResult solve(const Example& e, const std::string& solver) {
  SolveResult r = make_solver(solver, {})->solve(e.problem, SolveOptions{});
  if (r.plan) EXPECT_EQ(validate_plan(e.problem, *r.plan), "") << solver;
  return r;
}

std::string plan_text(const Example& e, const SolveResult& r) {
  std::string out;
  for (const PlanStep& s : r.plan->steps) out += (out.empty() ? "" : " ") + e.problem.part_names()[s.part];
  return out;
}

TEST(WavePropagation, Fig7WavesEventsAndSequencesForTheTestAssembly) {
  Example e = example("fig01-test-assembly", {"C3", "C5"});
  WaveRun r = run(e, WaveAlgorithm::mwp);
  const Problem& p = e.problem;
  // Fig. 7's wave columns.
  EXPECT_EQ(level_text(p, r.waves.tau[0], 1), "C2 C4");
  EXPECT_EQ(level_text(p, r.waves.tau[1], 1), "C4 C6");
  EXPECT_EQ(level_text(p, r.waves.tau[0], 2), "C1");
  EXPECT_EQ(level_text(p, r.waves.tau[1], 2), "C1 C7");
  EXPECT_EQ(r.waves.last_tau_level, 2);  // "At T = 3, there are no more components for tau wave propagation"
  // Its events: (tau3_0 beta_2), (tau5_0 beta_3), (tau3_1 tau5_1 beta_2) at C4, (tau3_2 tau5_2 beta_1) at C1.
  ASSERT_EQ(r.result.events.size(), 4u);
  EXPECT_EQ(r.waves.beta[index_of(e.model, "C3")], 2);
  EXPECT_EQ(r.waves.beta[index_of(e.model, "C5")], 3);
  EXPECT_EQ(p.part_names()[r.result.events[2].meeting], "C4");
  EXPECT_EQ(r.waves.beta[r.result.events[2].meeting], 2);
  EXPECT_EQ(p.part_names()[r.result.events[3].meeting], "C1");
  EXPECT_EQ(r.waves.beta[r.result.events[3].meeting], 1);
  // Its last column, S for C at T = 0, 1, 2.
  ASSERT_EQ(r.result.best_by_time.size(), 3u);
  EXPECT_EQ(names(p, r.result.best_by_time[0]), "C2 C3 C7 C6 C5");
  EXPECT_EQ(names(p, r.result.best_by_time[1]), "C1 C4 C3 C5");
  EXPECT_EQ(names(p, r.result.best_by_time[2]), "C1 C4 C3 C5");
  // Section 1.1: {C3} needs {C2, C3}; {C5} needs 3 removals ({C7, C6, C5} or {C1, C4, C5}).
  EXPECT_EQ(names(p, event_sequence(r.graph, r.waves, index_of(e.model, "C3"), {0})), "C2 C3");
  EXPECT_EQ(event_sequence(r.graph, r.waves, index_of(e.model, "C5"), {1}).size(), 3u);
  for (const char* solver : {"mwp", "pie", "exact"}) EXPECT_EQ(solve(e, solver).plan->steps.size(), 4u) << solver;
  EXPECT_EQ(plan_text(e, solve(e, "pie")), "C1 C4 C3 C5");
}

TEST(WavePropagation, Fig1CompleteSequenceIsAPlan) {
  Example e = example("fig01-test-assembly", {});
  std::vector<StepChoice> steps;
  Mask remaining = e.problem.all();
  for (const char* name : {"C9", "C7", "C1", "C2", "C8", "C6", "C4", "C3", "C5"}) {
    size_t q = index_of(e.model, name);
    auto cell = e.problem.first_free_cell(q, remaining);
    ASSERT_TRUE(cell) << name;
    steps.push_back({q, *cell, {}});
    remaining -= part_bit(q);
  }
  EXPECT_EQ(validate_plan(e.problem, make_plan(e.problem, steps)), "");
}

TEST(WavePropagation, Figs3To6MachineViceAttributesAndCommonSequence) {
  Example e = example("fig03-machine-vice", {"C4", "C5"});
  WaveRun r = run(e, WaveAlgorithm::mwp);
  auto at = [&](const char* n) { return index_of(e.model, n); };
  auto ri = [&](const char* i, const char* j) { return r.graph.influence[at(i)].has(at(j)); };
  EXPECT_TRUE(r.graph.boundary.has(at("C1")));   // Delta_1 = TRUE
  EXPECT_FALSE(r.graph.boundary.has(at("C2")));  // Delta_2 = FALSE
  EXPECT_TRUE(ri("C4", "C2"));                     // RI_4^2: C2 is threaded into C4
  EXPECT_FALSE(ri("C4", "C3"));
  EXPECT_TRUE(ri("C2", "C1"));
  EXPECT_TRUE(ri("C5", "C2"));
  EXPECT_EQ(r.waves.beta[at("C1")], 1);
  EXPECT_EQ(r.waves.beta[at("C2")], 2);
  EXPECT_EQ(r.waves.tau[1][at("C2")], 1);  // Fig. 5: C2 in tau5_1, C1 in tau5_2
  EXPECT_EQ(r.waves.tau[1][at("C1")], 2);
  // Fig. 6: the event at C2 (tau5_1, tau4_1, beta_2), m = 2, gives {C1, C2, C4, C5}.
  const WaveEvent& common = r.result.events[2];
  EXPECT_EQ(e.problem.part_names()[common.meeting], "C2");
  EXPECT_EQ(common.targets.size(), 2u);
  EXPECT_EQ(names(e.problem, common.sequence), "C1 C2 C4 C5");
  EXPECT_EQ(plan_text(e, solve(e, "mwp")), "C1 C2 C4 C5");
  EXPECT_EQ(plan_text(e, solve(e, "pie")), "C1 C2 C4 C5");
}

TEST(WavePropagation, Fig11PhiEventsForTheWheelSupport) {
  Example e = example("fig08-wheel-support", {"C5", "C6", "C7"});
  WaveRun r = run(e, WaveAlgorithm::pie);
  std::vector<std::string> got;
  for (const WaveEvent& ev : r.result.events)
    got.push_back("T" + std::to_string(ev.time) + " " + event_kind_name(ev.kind) + " " + names(e.problem, ev.targets) + " at " +
                  e.problem.part_names()[ev.meeting] + " beta" + std::to_string(r.waves.beta[ev.meeting]));
  std::vector<std::string> fig11 = {
      "T0 phi1 C5 at C5 beta2",       "T0 phi1 C6 at C6 beta2", "T0 phi1 C7 at C7 beta2",
      "T1 phi2 C5 C6 C7 at C4 beta1", "T1 phi2 C5 C6 at C5 beta2", "T1 phi2 C5 C6 C7 at C6 beta2",
      "T1 phi2 C6 C7 at C7 beta2"};
  EXPECT_EQ(got, fig11);
  // Section 3.2: disjoint OS {C4, Cx} for each target.
  for (size_t k = 0; k < 3; ++k) EXPECT_EQ(r.result.events[k].sequence.size(), 2u);
  EXPECT_EQ(plan_text(e, solve(e, "pie")).size(), std::string("C4 C5 C6 C7").size());
}

TEST(WavePropagation, Fig14EventCounts) {
  struct Row {
    const char* file;
    std::vector<std::string> targets;
    size_t mwp, pie;
  };
  for (const Row& row : std::vector<Row>{{"fig01-test-assembly", {"C3", "C5"}, 4, 4},
                                         {"fig03-machine-vice", {"C4", "C5"}, 4, 4},
                                         {"fig08-wheel-support", {"C5", "C6", "C7"}, 13, 7},
                                         {"fig10-toy", {"C3", "C4"}, 8, 6}}) {
    Example e = example(row.file, row.targets);
    EXPECT_EQ(run(e, WaveAlgorithm::mwp).result.events.size(), row.mwp) << row.file;
    EXPECT_EQ(run(e, WaveAlgorithm::pie).result.events.size(), row.pie) << row.file;
    // The solvers report the same counts.
    EXPECT_EQ(solve(e, "mwp").stats.counters.at("events"), row.mwp) << row.file;
    EXPECT_EQ(solve(e, "pie").stats.counters.at("events"), row.pie) << row.file;
  }
}

// Our lower-bound stop: without it the wheel support's waves run on (19 and 15 events) to the
// same S, so the stop changes the work, never the answer.
TEST(WavePropagation, LowerBoundStopSavesEventsOnly) {
  Example e = example("fig08-wheel-support", {"C5", "C6", "C7"});
  WaveRun mwp = run(e, WaveAlgorithm::mwp, false), pie = run(e, WaveAlgorithm::pie, false);
  EXPECT_EQ(mwp.result.events.size(), 19u);
  EXPECT_EQ(pie.result.events.size(), 15u);
  EXPECT_EQ(mwp.result.sequence.size(), 4u);
  EXPECT_EQ(pie.result.sequence.size(), 4u);
  EXPECT_EQ(mwp.result.stopped_by, "waves ended");
  EXPECT_EQ(run(e, WaveAlgorithm::mwp).result.stopped_by, "lower bound");
}

TEST(WavePropagation, Fig10ToyMwpAtT1PieAtT2) {
  Example e = example("fig10-toy", {"C3", "C4"});
  WaveRun mwp = run(e, WaveAlgorithm::mwp), pie = run(e, WaveAlgorithm::pie);
  EXPECT_EQ(names(e.problem, mwp.result.best_by_time[1]), "C1 C2 C3 C4");
  // PIE at T = 1 still has the phi-1 sequences, {C6, C5, C4} and {C1, C2, C3}.
  std::vector<size_t> t1 = pie.result.best_by_time[1];
  std::sort(t1.begin(), t1.end());
  EXPECT_EQ(names(e.problem, t1), "C1 C2 C3 C4 C5 C6");
  EXPECT_EQ(names(e.problem, pie.result.best_by_time[2]), "C1 C2 C3 C4");
  bool phi3_at_c2 = false;
  for (const WaveEvent& ev : pie.result.events)
    phi3_at_c2 |= ev.time == 2 && ev.kind == WaveEvent::Kind::phi3 && e.problem.part_names()[ev.meeting] == "C2" &&
                  ev.targets.size() == 2 && names(e.problem, ev.sequence) == "C1 C2 C3 C4";
  EXPECT_TRUE(phi3_at_c2);
  for (const WaveEvent& ev : pie.result.events) EXPECT_NE(ev.time, 1);  // no phi event at T = 1
}

TEST(WavePropagation, Fig12GearReducerOptimalSequenceWithAndWithoutFasteners) {
  const std::vector<std::string> targets = {"C2", "C3", "C4", "C12", "C13", "C16", "C20", "C22"};
  Example e = example("fig12-gear-reducer", targets);
  WaveRun r = run(e, WaveAlgorithm::pie);
  EXPECT_EQ(names(e.problem, r.result.sequence), "C1 C2 C3 C4 C14 C13 C12 C15 C16 C23 C22 C21 C20");
  // The four events the paper names: (tau2 tau3 tau4 beta^3), (tau12 tau13 beta^2), (tau16 beta_2),
  // (tau20 tau22 beta^2).
  auto has = [&](const std::string& who, WaveEvent::Kind kind) {
    for (const WaveEvent& ev : r.result.events)
      if (names(e.problem, ev.targets) == who && ev.kind == kind) return true;
    return false;
  };
  EXPECT_TRUE(has("C2 C3 C4", WaveEvent::Kind::phi2));
  EXPECT_TRUE(has("C12 C13", WaveEvent::Kind::phi2));
  EXPECT_TRUE(has("C16", WaveEvent::Kind::phi1));
  EXPECT_EQ(r.waves.beta[index_of(e.model, "C16")], 2);
  EXPECT_TRUE(has("C20 C22", WaveEvent::Kind::phi3));
  for (const char* solver : {"pie", "mwp"})
    EXPECT_EQ(plan_text(e, solve(e, solver)), "J1 C1 C2 C3 C4 J2 C14 C13 C12 J3 C15 C16 J4 C23 C22 C21 C20") << solver;
  EXPECT_EQ(solve(e, "exact").plan->steps.size(), 17u);  // the stated OS is optimal here
}

// A node budget caps the events (MWP's 2022 on the gear reducer) and says so; the best S so far
// is still a valid plan.
TEST(WavePropagation, NodeBudgetStopsTheEvents) {
  Example e = example("fig12-gear-reducer", {"C2", "C3", "C4", "C12", "C13", "C16", "C20", "C22"});
  SolveOptions o;
  o.budget.nodes = 50;
  SolveResult r = make_solver("mwp", {})->solve(e.problem, o);
  EXPECT_EQ(r.stats.counters.at("events"), 50);
  EXPECT_EQ(r.stats.stopped_by, StopReason::node_limit);
  ASSERT_TRUE(r.plan);
  EXPECT_EQ(validate_plan(e.problem, *r.plan), "");
}

// Section 4's fasteners go in before the part they hold. The two stages can miss the optimum:
// t leaves at once once its three screws are out, or after the plain part a; planned without
// fasteners t looks free, so the screws are inserted (4 removals) where a, t takes 2.
TEST(WavePropagation, FastenersInsertedBeforeThePartTheyHold) {
  std::string file = test::write_file("fastened.yaml", R"(precedence: 1
parts: [t, a, j1, j2, j3]
fasteners: [j1, j2, j3]
directions: {up: [0, 0, 1], x: [1, 0, 0]}
removal:
  t: [{after: [j1, j2, j3], along: [up]}, {after: [a], along: [x]}]
  a: [{after: [], along: [x]}]
  j1: [{after: [], along: [up]}]
  j2: [{after: [], along: [up]}]
  j3: [{after: [], along: [up]}]
)");
  Problem p = removals_problem(file, {"t"});
  for (const char* solver : {"mwp", "pie"}) {
    SolveResult r = make_solver(solver, {})->solve(p, {});
    ASSERT_TRUE(r.plan);
    EXPECT_EQ(sequence_text(p, *r.plan), "j1, j2, j3, t") << solver;
    EXPECT_EQ(r.stats.counters.at("n_s"), 1);
    EXPECT_EQ(validate_plan(p, *r.plan), "");
  }
  EXPECT_EQ(make_solver("exact", {})->solve(p, {}).plan->steps.size(), 2u);
}

TEST(WavePropagation, NoPlanWhenTheWavesCannotReachATarget) {
  // t needs both a and b gone: not one-dependent, so the beta wave never reaches it.
  std::string file = test::write_file("two-dependent.yaml", R"(precedence: 1
parts: [t, a, b]
directions: {up: [0, 0, 1]}
removal:
  t: [{after: [a, b], along: [up]}]
  a: [{after: [], along: [up]}]
  b: [{after: [], along: [up]}]
)");
  Problem p = removals_problem(file, {"t"});
  for (const char* solver : {"mwp", "pie"}) EXPECT_FALSE(make_solver(solver, {})->solve(p, {}).plan) << solver;
  EXPECT_TRUE(make_solver("exact", {})->solve(p, {}).plan);
}

// Against the exact oracle on 600 random problems, one-dependent and general: every plan is valid
// and never has fewer removals than the minimum; on one-dependent problems both always find one;
// the lower-bound stop never changes n_S; the same problem gives the same plan.
TEST(WavePropagation, NeverBetterThanExactAndAlwaysValidOnRandomProblems) {
  size_t problems = 0, optimal[2] = {0, 0}, found[2] = {0, 0};
  for (unsigned seed = 1; seed <= 300; ++seed)
    for (bool one_dependent : {true, false}) {
      datasets::RandomPrecedenceOptions ro;
      ro.parts = 6 + seed % 7;
      ro.targets = 1 + seed % 4;
      ro.one_dependent = one_dependent;
      ro.density = one_dependent ? 0.3 : 0.2;
      ro.seed = seed;
      PrecedenceModel m = datasets::random_precedence(ro);
      ProblemOptions o;
      o.objective.kind = ObjectiveKind::removals;
      Problem p = make_problem(m, o);
      ++problems;
      SolveResult exact = make_solver("exact", {})->solve(p, {});
      ASSERT_TRUE(exact.plan) << m.source;  // feasible by construction
      for (int a = 0; a < 2; ++a) {
        const char* name = a ? "pie" : "mwp";
        SolveResult r = make_solver(name, {})->solve(p, {});
        SolveResult again = make_solver(name, {})->solve(p, {});
        SolveResult unstopped = make_solver(name, {{"stop_at_bound", "false"}})->solve(p, {});
        ASSERT_EQ(r.plan.has_value(), unstopped.plan.has_value()) << name << " " << m.source;
        if (one_dependent) EXPECT_TRUE(r.plan) << name << " " << m.source;
        if (!r.plan) continue;
        ++found[a];
        EXPECT_EQ(validate_plan(p, *r.plan), "") << name << " " << m.source;
        EXPECT_GE(r.plan->steps.size(), exact.plan->steps.size()) << name << " " << m.source;
        EXPECT_EQ(unstopped.plan->steps.size(), r.plan->steps.size()) << name << " " << m.source;
        EXPECT_EQ(sequence_text(p, *again.plan), sequence_text(p, *r.plan)) << name;
        optimal[a] += r.plan->steps.size() == exact.plan->steps.size();
      }
    }
  std::cout << "[ waves    ] " << problems << " random problems: mwp found " << found[0] << ", optimal " << optimal[0]
            << "; pie found " << found[1] << ", optimal " << optimal[1] << "\n";
  EXPECT_GT(optimal[1], problems / 2);  // usually optimal (validation.md has the rates)
  EXPECT_LT(optimal[1], problems);      // but not always: a heuristic
}

}  // namespace
}  // namespace apart
