// Planners behind one interface (the OMPL model): each solver declares its parameters (type,
// default, range), is created by name from the registry, and solves a Problem within a budget.
#pragma once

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
  bool progress = false;                // a line on stderr every few seconds
  std::ostream* search_tree = nullptr;  // DOT of the search tree, where the solver has one
  size_t search_tree_limit = 2000;      // nodes drawn at most
  std::ostream* trace = nullptr;        // the solver's working, for people, where it has one
};

class Solver {
 public:
  virtual ~Solver() = default;
  virtual SolveResult solve(const Problem& problem, const SolveOptions& options) = 0;
};

struct SolverInfo {
  std::string name, summary;
  std::vector<ParamSpec> params;
  std::function<std::unique_ptr<Solver>(const Params&)> make;
};

// All solvers, in name order.
const std::vector<SolverInfo>& solver_registry();
// Throws std::invalid_argument for an unknown name, listing the valid ones.
const SolverInfo& find_solver(const std::string& name);
std::unique_ptr<Solver> make_solver(const std::string& name, const std::map<std::string, std::string>& params);

}  // namespace apart
