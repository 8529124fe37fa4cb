// Planners behind one interface (the OMPL model): each solver declares its parameters (type,
// default, range), is created by name from the registry, and solves a Problem within a budget.
#pragma once

#include <atomic>

#include "core/report.h"
#include "planning/plan.h"

#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace apart {

struct ParamSpec {
  enum class Type { integer, real, boolean } type;
  std::string name, help;
  double default_value, min, max;  // booleans: 0 or 1
};

// Parameter values by name, checked against the solver's specs.
class Params {
 public:
  Params() = default;
  // Fills defaults and overrides them with `given` (text values); unknown names, bad numbers
  // and values out of range throw std::invalid_argument listing what is valid.
  Params(const std::vector<ParamSpec>& specs, const std::map<std::string, std::string>& given, const std::string& solver);
  double real(const std::string& name) const;
  long integer(const std::string& name) const { return static_cast<long>(real(name)); }
  bool boolean(const std::string& name) const { return real(name) != 0; }
  const std::map<std::string, double>& values() const { return values_; }
  std::string describe() const;  // "a=1 b=0.5" in name order

 private:
  std::map<std::string, double> values_;
};

struct Budget {
  double seconds = 0;  // 0: none
  size_t nodes = 0;    // 0: none
};

struct SolveOptions {
  Budget budget;
  unsigned seed = 1;
  Reporter report;                      // a progress message every few seconds
  std::ostream* search_tree = nullptr;  // DOT of the search tree, where the solver has one
  size_t search_tree_limit = 2000;      // nodes drawn at most
  std::ostream* trace = nullptr;        // the solver's working, for people, where it has one
  // Set by another thread: the search stops at its next budget check (reported as the time
  // limit; whoever cancels it throws the result away). The exact solver's guiding beam.
  const std::atomic<bool>* cancel = nullptr;
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual SolveResult solve(const Problem& problem, const SolveOptions& options) = 0;
};

// What a solver can do, declared so that the command line, the runner and the bindings can
// refuse what it cannot (the OMPL PlannerSpecs idea) instead of silently ignoring an option.
struct SolverCapabilities {
  bool proves_optimality = false;  // can certify that its plan is optimal (or that none exists)
  bool search_tree = false;        // draws its search tree (SolveOptions::search_tree, --dot)
  bool trace = false;              // writes its working for people (SolveOptions::trace, --trace)
  bool seeded = false;             // randomised: the result depends on SolveOptions::seed
  bool subassemblies = true;       // takes subassembly steps when the problem allows them
  bool connected = true;           // keeps every state connected when the problem asks (Problem::require_connected)
  // Plans selective disassembly (reaching targets). Given complete disassembly it makes every
  // part that is not fixed a target, and may then find no plan where one exists.
  bool selective = false;
  // The objectives it minimises; on others it plans by its own rule and the plan is costed by
  // the problem's objective. Empty: every objective.
  std::vector<ObjectiveKind> minimises;
  bool minimises_objective(ObjectiveKind kind) const;
};

struct SolverInfo {
  std::string name, summary;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Solver>(const Params&)> make;
  SolverCapabilities capabilities;
};

// All solvers, in name order.
const std::vector<SolverInfo>& solver_registry();
// Throws std::invalid_argument for an unknown name, listing the valid ones.
const SolverInfo& find_solver(const std::string& name);
std::unique_ptr<Solver> make_solver(const std::string& name, const std::map<std::string, std::string>& params);

// Throws std::invalid_argument when `options` asks for something the solver cannot do (a
// search tree, a trace), naming the solver and the option.
// The registered solvers that have a capability, comma separated ("ga, beam").
std::string solvers_with(bool SolverCapabilities::*capability);

void check_solve_options(const SolverInfo& info, const SolveOptions& options);
// Throws std::invalid_argument when connected states are asked of a solver that cannot keep them.
void check_connected(const SolverInfo& info, bool connected);
// Throws std::invalid_argument when subassembly steps are allowed to a solver that never takes them.
void check_subassemblies(const SolverInfo& info, bool subassemblies);

// The one way to solve: checks the options against the solver's capabilities, solves, and
// re-checks the plan with validate_plan. An invalid plan is a solver bug: std::logic_error
// naming the solver and what is wrong.
SolveResult solve_and_validate(const SolverInfo& info, const Params& params, const Problem& problem,
                               const SolveOptions& options);
SolveResult solve_and_validate(const std::string& solver, const std::map<std::string, std::string>& params,
                               const Problem& problem, const SolveOptions& options);

}  // namespace apart
