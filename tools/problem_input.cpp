#include "problem_input.h"

#include "core/error.h"
#include "planning/precedence_problem.h"

#include <chrono>

namespace apart::cli {

LoadedProblem load_problem(const InputOptions& input, const TableOptions& table_options, const ProblemOptions& options,
                           const std::vector<std::pair<std::string, std::string>>& threaded, const std::string& where) {
  LoadedProblem out;
  out.source = input.path;
  const bool generated_precedence = !input.generator.family.empty() && is_precedence_family(input.generator.family);
  if (generated_precedence || (input.generator.family.empty() && is_precedence_file(input.path))) {
    if (!threaded.empty()) throw_input_error(where.empty() ? input.path : where, 0, "threaded annotations need geometry, not a precedence file");
    PrecedenceModel model = generated_precedence ? generate_precedence(input.generator, where) : load_precedence(input.path);
    out.table = model.table;
    out.problem.emplace(make_problem(model, options));
    return out;
  }
  Assembly assembly = load_input(input);
  for (const auto& [screw, part] : threaded) {
    for (const std::string& n : {screw, part})
      if (!assembly.find(n)) throw_input_error(where.empty() ? input.path : where, 0, "threaded names unknown part '" + n + "'");
    assembly.annotations.push_back({"threaded", screw, part, 0});
  }
  auto start = std::chrono::steady_clock::now();
  out.table = std::make_shared<const BlockingTable>(build_table(assembly, table_options, input.path));
  out.table_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.problem.emplace(make_problem(assembly, out.table, options));
  return out;
}

}  // namespace apart::cli
