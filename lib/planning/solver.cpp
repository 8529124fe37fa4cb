#include "planning/solver.h"

#include "planning/solvers.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace apart {

Params::Params(const std::vector<ParamSpec>& specs, const std::map<std::string, std::string>& given, const std::string& solver) {
  for (const ParamSpec& s : specs) values_[s.name] = s.default_value;
  for (const auto& entry : given) {
    const std::string &name = entry.first, &text = entry.second;  // not a structured binding: the lambda captures it
    auto spec = std::find_if(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; });
    if (spec == specs.end()) {
      std::string valid;
      for (const ParamSpec& s : specs) valid += (valid.empty() ? "" : ", ") + s.name;
      throw std::invalid_argument("solver '" + solver + "' has no parameter '" + name + "' (valid: " +
                                  (valid.empty() ? "none" : valid) + ")");
    }
    double value;
    if (spec->type == ParamSpec::Type::boolean) {
      if (text == "true" || text == "1" || text == "yes" || text == "on") value = 1;
      else if (text == "false" || text == "0" || text == "no" || text == "off") value = 0;
      else throw std::invalid_argument("parameter '" + name + "' of solver '" + solver + "' is a boolean, got '" + text + "'");
    } else {
      size_t used = 0;
      try {
        value = std::stod(text, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != text.size() || !std::isfinite(value) ||
          (spec->type == ParamSpec::Type::integer && value != std::floor(value)))
        throw std::invalid_argument("parameter '" + name + "' of solver '" + solver + "' needs " +
                                    (spec->type == ParamSpec::Type::integer ? "an integer" : "a number") + ", got '" + text + "'");
    }
    if (value < spec->min || value > spec->max) {
      std::ostringstream range;
      range << "[" << spec->min << ", " << spec->max << "]";
      throw std::invalid_argument("parameter '" + name + "' of solver '" + solver + "' must lie in " + range.str() + ", got " + text);
    }
    values_[name] = value;
  }
}

double Params::real(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw std::logic_error("no parameter " + name);
  return it->second;
}

std::string Params::describe() const {
  std::ostringstream out;
  for (const auto& [name, value] : values_) out << (out.tellp() > 0 ? " " : "") << name << "=" << value;
  return out.str();
}

const std::vector<SolverInfo>& solver_registry() {
  static const std::vector<SolverInfo> registry = [] {
    std::vector<SolverInfo> all = {exact_solver_info(), bnb_solver_info(), greedy_solver_info(), beam_solver_info(), mwp_solver_info(), pie_solver_info(), genetic_solver_info()};
    std::sort(all.begin(), all.end(), [](const SolverInfo& a, const SolverInfo& b) { return a.name < b.name; });
    return all;
  }();
  return registry;
}

const SolverInfo& find_solver(const std::string& name) {
  for (const SolverInfo& s : solver_registry())
    if (s.name == name) return s;
  std::string valid;
  for (const SolverInfo& s : solver_registry()) valid += (valid.empty() ? "" : ", ") + s.name;
  throw std::invalid_argument("unknown solver '" + name + "' (valid: " + valid + ")");
}

std::unique_ptr<Solver> make_solver(const std::string& name, const std::map<std::string, std::string>& params) {
  const SolverInfo& info = find_solver(name);
  return info.make(Params(info.params, params, name));
}

}  // namespace apart

namespace apart {

bool SolverCapabilities::minimises_objective(ObjectiveKind kind) const {
  return minimises.empty() || std::find(minimises.begin(), minimises.end(), kind) != minimises.end();
}

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::finished: return "";
    case StopReason::time_limit: return "time";
    case StopReason::node_limit: return "nodes";
    case StopReason::first_solution: return "first";
    case StopReason::threshold: return "threshold";
    case StopReason::state_guard: return "states";
  }
  return "";
}

namespace {
}  // namespace

std::string solvers_with(bool SolverCapabilities::*capability) {
  std::string out;
  for (const SolverInfo& s : solver_registry())
    if (s.capabilities.*capability) out += (out.empty() ? "" : ", ") + s.name;
  return out;
}

void check_solve_options(const SolverInfo& info, const SolveOptions& options) {
  if (options.search_tree && !info.capabilities.search_tree)
    throw std::invalid_argument("solver '" + info.name + "' has no search tree to draw (solvers that do: " +
                                solvers_with(&SolverCapabilities::search_tree) + ")");
  if (options.trace && !info.capabilities.trace)
    throw std::invalid_argument("solver '" + info.name + "' has no trace (solvers that do: " +
                                solvers_with(&SolverCapabilities::trace) + ")");
}

void check_connected(const SolverInfo& info, bool connected) {
  if (connected && !info.capabilities.connected)
    throw std::invalid_argument("solver '" + info.name + "' plans by its own rules and cannot keep states connected (solvers that do: " +
                                solvers_with(&SolverCapabilities::connected) + ")");
}

void check_subassemblies(const SolverInfo& info, bool subassemblies) {
  if (subassemblies && !info.capabilities.subassemblies)
    throw std::invalid_argument("solver '" + info.name + "' removes one part at a time and takes no subassembly steps (solvers that do: " +
                                solvers_with(&SolverCapabilities::subassemblies) + ")");
}

SolveResult solve_and_validate(const SolverInfo& info, const Params& params, const Problem& problem, const SolveOptions& options) {
  check_solve_options(info, options);
  check_connected(info, problem.connected_required());
  check_subassemblies(info, problem.subassemblies());
  SolveResult result = info.make(params)->solve(problem, options);
  if (result.plan) {
    std::string invalid = validate_plan(problem, *result.plan);
    if (!invalid.empty()) throw std::logic_error("solver " + info.name + " returned an invalid plan: " + invalid);
    if (result.stats.proven_optimal) result.stats.lower_bound = result.plan->cost;
    if (result.stats.lower_bound && *result.stats.lower_bound > result.plan->cost + 1e-9 * (1 + result.plan->cost))
      throw std::logic_error("solver " + info.name + " proved a lower bound above its own plan's cost");
  } else if (result.stats.proven_optimal) {
    result.stats.lower_bound.reset();  // no plan exists: nothing to bound
  }
  return result;
}

SolveResult solve_and_validate(const std::string& solver, const std::map<std::string, std::string>& params,
                               const Problem& problem, const SolveOptions& options) {
  const SolverInfo& info = find_solver(solver);
  return solve_and_validate(info, Params(info.params, params, solver), problem, options);
}

}  // namespace apart
