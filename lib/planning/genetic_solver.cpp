// ga: Giri 2019's genetic algorithm over the part contact graph's edges (edge_cut_decoder.h):
// roulette-wheel reproduction (probability f / sum f), random mating, single-point crossover
// with probability pcross, mutation with probability pmut per gene, the paper's defaults
// (a1 = 20, a2 = 2, pcross = 0.9, pmut = 0.01). Where the paper is silent we chose:
//   crossover repair: a child keeps its first parent's genes up to the cut, then the missing
//     edges in the order the second parent has them (so it stays a permutation);
//   mutation: a gene swaps places with another chosen at random;
//   selection weights: a negative fitness counts as 0 (all zero: uniform);
//   no elitism; the best chromosome ever seen is kept aside;
//   population 40 and 100 generations (the paper gives neither);
//   repair (on unless `repair: 0`): a cut that cannot be made yet waits for one that can
//     (decode_chromosome), the chromosome becomes the order the cuts were made in, and its plan
//     follows its legal removals and is completed by the first removable parts
//     (main_assembly_steps). Without it, random permutations of a contact graph with more than
//     a few parts almost never decode without an illegal cut (no feasible plan on random
//     problems of 9 parts and up), and a part between two others in the contact graph can never
//     leave alone. `repair: 0` is the paper's GA, which the Giri 2019 tables use.
// Every chromosome with no illegal cut reaches fitness TC1, so the fitness cannot rank feasible
// sequences; beyond the paper, the solver returns the feasible plan cheapest under the problem's
// objective (ties: the first found) and counts the distinct feasible sequences (Table 2's list).
#include "planning/edge_cut_decoder.h"
#include "planning/search_clock.h"
#include "planning/solvers.h"

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

namespace apart {
namespace {

using Chromosome = std::vector<size_t>;

Chromosome crossover(const Chromosome& first, const Chromosome& second, size_t cut) {
  Chromosome child(first.begin(), first.begin() + static_cast<long>(cut));
  std::vector<bool> used(first.size(), false);
  for (size_t g : child) used[g] = true;
  for (size_t g : second)
    if (!used[g]) child.push_back(g);
  return child;
}

class GeneticSolver : public Solver {
 public:
  explicit GeneticSolver(const Params& p) : params_(p) {}

  SolveResult solve(const Problem& problem, const SolveOptions& options) override {
    SearchClock clock(options, "ga");
    SolveResult result;
    Stats& st = result.stats;
    const std::vector<ContactEdge> edges = contact_edges(problem);
    const size_t n = edges.size();
    const size_t population = static_cast<size_t>(params_.integer("population"));
    const long generations = params_.integer("generations");
    const double pcross = params_.real("pcross"), pmut = params_.real("pmut");
    const GiriWeights weights{params_.real("a1"), params_.real("a2")};
    const bool repair = params_.boolean("repair");
    Chromosome repaired;
    std::mt19937 rng(options.seed);
    std::uniform_real_distribution<double> unit(0, 1);

    std::set<std::string> feasible;  // distinct sequences without an illegal cut
    std::optional<Plan> best;
    double best_fitness = -1e300;
    size_t evaluations = 0, fewest_operations = 0;  // 0: no feasible sequence yet
    auto evaluate = [&](Chromosome& c) {
      ++evaluations;
      DecodedChromosome d = decode_chromosome(problem, edges, c, weights, repair ? &repaired : nullptr);
      if (repair) c.swap(repaired);
      if (d.violations == 0 && feasible.insert(operations_text(problem, d)).second && options.trace && feasible.size() <= 100000)
        *options.trace << "ga: feasible " << feasible.size() << " (fitness " << d.fitness() << "): " << operations_text(problem, d) << "\n";
      best_fitness = std::max(best_fitness, d.fitness());
      if (d.violations == 0 && (fewest_operations == 0 || d.operations.size() < fewest_operations))
        fewest_operations = d.operations.size();
      if (auto steps = main_assembly_steps(problem, d, repair)) {
        Plan plan = make_plan(problem, *steps);
        if (!best || plan.cost < best->cost) {
          best = plan;
          if (st.seconds_to_first < 0) st.seconds_to_first = clock.seconds();
          st.seconds_to_best = clock.seconds();
          ++st.solutions_found;
        }
      }
      return d.fitness();
    };

    std::vector<Chromosome> pop(population);
    std::vector<double> fitness(population);
    for (size_t i = 0; i < population; ++i) {
      pop[i].resize(n);
      std::iota(pop[i].begin(), pop[i].end(), size_t(0));
      std::shuffle(pop[i].begin(), pop[i].end(), rng);
      fitness[i] = evaluate(pop[i]);
    }
    long g = 0;
    for (; g < generations && n > 1; ++g) {
      if (StopReason why = clock.over_budget(evaluations, 1); why != StopReason::finished) {  // a generation: costly
        st.stopped_by = why;
        break;
      }
      // Reproduction: a roulette wheel on the fitness values.
      std::vector<double> weight(population);
      for (size_t i = 0; i < population; ++i) weight[i] = std::max(0.0, fitness[i]);
      if (std::accumulate(weight.begin(), weight.end(), 0.0) <= 0) std::fill(weight.begin(), weight.end(), 1.0);
      std::discrete_distribution<size_t> wheel(weight.begin(), weight.end());
      std::vector<Chromosome> next(population);
      for (size_t i = 0; i < population; ++i) next[i] = pop[wheel(rng)];
      std::shuffle(next.begin(), next.end(), rng);  // mated at random
      for (size_t i = 0; i + 1 < population; i += 2)
        if (unit(rng) < pcross) {
          size_t cut = std::uniform_int_distribution<size_t>(1, n - 1)(rng);
          Chromosome a = crossover(next[i], next[i + 1], cut), b = crossover(next[i + 1], next[i], cut);
          next[i] = std::move(a), next[i + 1] = std::move(b);
        }
      for (Chromosome& c : next)
        for (size_t k = 0; k < n; ++k)
          if (unit(rng) < pmut) std::swap(c[k], c[std::uniform_int_distribution<size_t>(0, n - 1)(rng)]);
      pop = std::move(next);
      for (size_t i = 0; i < population; ++i) fitness[i] = evaluate(pop[i]);
      clock.report(evaluations, best ? best->cost : 0);
    }
    result.plan = best;
    st.nodes_expanded = evaluations;
    st.counters["evaluations"] = static_cast<double>(evaluations);
    st.counters["generations"] = static_cast<double>(g);
    st.counters["edges"] = static_cast<double>(n);
    st.counters["distinct_feasible"] = static_cast<double>(feasible.size());
    st.counters["best_fitness"] = best_fitness;
    st.counters["fewest_operations"] = static_cast<double>(fewest_operations);  // of a feasible sequence, subassembly splits included
    st.counters["tc1"] = static_cast<double>(n) * weights.a1;
    st.seconds = clock.seconds();
    return result;
  }

 private:
  Params params_;
};

}  // namespace

SolverInfo genetic_solver_info() {
  using T = ParamSpec::Type;
  return {"ga",
          "Giri 2019 genetic algorithm: edge-cut permutations of the part contact graph, fitness TC1 + TC2 + TC3",
          {{T::integer, "population", "chromosomes per generation", 40, 2, 100000},
           {T::integer, "generations", "generations after the first", 100, 0, 1e7},
           {T::real, "pcross", "crossover probability", 0.9, 0, 1},
           {T::real, "pmut", "mutation probability per gene", 0.01, 0, 1},
           {T::real, "a1", "edge value constant (TC1 = n a1)", 20, 0, 1e9},
           {T::real, "a2", "edge cut constant (k1 = (n - s1) a2)", 2, 0, 1e9},
           {T::boolean, "repair", "cuts that cannot be made yet wait for one that can (0: the paper's decoding)", 1, 0, 1}},
          [](const Params& p) { return std::make_unique<GeneticSolver>(p); },
          {.trace = true, .seeded = true, .connected = false}};
}

}  // namespace apart
