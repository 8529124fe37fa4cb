#include "planning/solver.h"

#include "planning/solvers.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace apart {

Params::Params(const std::vector<ParamSpec>& specs, const std::map<std::string, std::string>& given, const std::string& solver) {
  for (const ParamSpec& s : specs) values_[s.name] = s.default_value;
  for (const auto& [name, text] : given) {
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
