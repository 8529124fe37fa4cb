#include "reports/plan_document.h"

#include "core/input_file.h"
#include "core/stable_hash.h"
#include "planning/plan_report.h"
#include "reports/report_json.h"

#include <cstdio>
#include <sstream>
#include <filesystem>

namespace apart {
namespace {

nlohmann::json benches_json(const Problem& whole, const std::vector<BenchPlan>& benches) {
  nlohmann::json out = nlohmann::json::array();
  for (const BenchPlan& b : benches) {
    nlohmann::json entry = plan_json(*b.bench.problem, b.result);
    entry.erase("schema");
    nlohmann::json parts = nlohmann::json::array();
    for (size_t q : b.bench.parts) parts.push_back(whole.part_names()[q]);
    entry["after_step"] = b.after_step + 1;
    entry["parts"] = parts;
    entry["held"] = whole.part_names()[b.bench.held];
    if (!b.benches.empty()) entry["bench"] = benches_json(whole, b.benches);
    out.push_back(entry);
  }
  return out;
}

void print_benches(std::ostream& out, const Problem& whole, const std::vector<BenchPlan>& benches, const std::string& indent) {
  for (const BenchPlan& b : benches) {
    out << "\n" << indent << "on the bench: the " << b.bench.parts.size() << " parts step " << b.after_step + 1 << " took out together, '"
        << whole.part_names()[b.bench.held] << "' held:\n";
    std::ostringstream plan;
    print_plan(plan, *b.bench.problem, b.result);
    std::istringstream lines(plan.str());
    for (std::string line; std::getline(lines, line);) out << indent << "  " << line << "\n";
    print_benches(out, whole, b.benches, indent + "  ");
  }
}

}  // namespace

nlohmann::json plan_document_json(const PlannedInput& on, const SolveResult& result, const PlanProvenance& how,
                                  const std::vector<BenchPlan>& benches) {
  const Problem& problem = *on.problem;
  nlohmann::json out = plan_json(problem, result);
  out["file"] = on.source;
  nlohmann::json input{{"file", how.path}};
  if (std::filesystem::is_regular_file(how.path)) {
    const std::string bytes = read_input_file(how.path, "input file");
    input["bytes"] = bytes.size();
    input["fnv1a64"] = stable_hash(bytes);
  }
  nlohmann::json given = nlohmann::json::object();
  for (const auto& [key, values] : how.given) given[key] = values;
  input["options"] = given;
  if (!how.defaults.empty()) {
    nlohmann::json taken = nlohmann::json::object();
    for (const InputDefault& d : how.defaults) {  // the clearance and the gap as applied (they come from the tessellation)
      const std::optional<Rational>* applied = d.key == "clearance" ? (on.assembly ? &on.assembly->clearance : nullptr)
                                               : d.key == "contact_gap" ? (on.assembly ? &on.assembly->contact_gap : nullptr)
                                                                        : nullptr;
      const bool measured = d.key == "clearance" || d.key == "contact_gap";
      taken[d.key] = !measured ? d.values : std::vector<std::string>{applied && *applied ? format_rational(**applied) : "0"};
    }
    if (how.default_time_limit) taken["time_limit"] = {std::to_string(static_cast<int>(*how.default_time_limit))};
    if (!how.default_params.empty()) taken["params"] = how.default_params;
    if (how.subassembly_fallback) taken["subassemblies"] = {"1"};
    if (how.overlap_fallback) taken["overlaps"] = {"pass"};
    if (how.cells_fallback) taken["directions"] = {"continuous"};
    if (how.connected_fallback) taken["connected"] = {"0"};
    input["defaults"] = taken;
  }
  out["input"] = input;
  if (on.assembly && !on.assembly->overlap_units.empty()) out["units"] = overlap_units_json(*on.assembly);
  if (on.assembly && !on.assembly->passing_overlaps.empty()) {
    nlohmann::json passing = nlohmann::json::array();
    for (const Assembly::OverlapPair& p : on.assembly->passing_overlaps)
      passing.push_back({{"parts", {p.first, p.second}}, {"overlap_volume", to_double(p.volume)}, {"overlap_volume_exact", format_rational(p.volume)}});
    out["passing_overlaps"] = passing;
  }
  if (on.assembly && !on.assembly->seated_inserts.empty()) {
    nlohmann::json seated = nlohmann::json::array();
    for (const Assembly::SeatedInsert& i : on.assembly->seated_inserts) seated.push_back({{"insert", i.insert}, {"host", i.host}});
    out["inserts_seated"] = seated;
  }
  if (!benches.empty()) out["bench"] = benches_json(problem, benches);
  out["solver"] = how.solver;
  out["objective"] = objective_name(problem.objective().kind);
  if (!how.note.empty()) out["note"] = how.note;
  return out;
}

void print_plan_document(std::ostream& out, const PlannedInput& on, const SolveResult& result, const PlanProvenance& how,
                         const std::vector<BenchPlan>& benches) {
  const Problem& problem = *on.problem;
  out << "plan for " << on.source << ": solver " << how.solver << ", objective " << objective_name(problem.objective().kind) << ", "
      << problem.part_count() << " parts, " << on.table->cell_count()
      << (on.table->continuous() ? " direction cells" : " directions") << "\n\n";
  print_plan(out, problem, result);
  auto interpenetrating = [&](const Rational& volume) {  // of an unexplained overlap, for people
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", to_double(volume));
    return std::string(" (they interpenetrate by ") + text + " " + on.assembly->units + "^" + std::to_string(on.assembly->dimension) +
           " with no joint to explain it)";
  };
  if (on.assembly)
    for (const Assembly::OverlapUnit& u : on.assembly->overlap_units) {
      std::string parts;
      for (const std::string& p : u.parts) parts += (parts.empty() ? "" : ", ") + p;
      out << "  unit " << u.name << ": " << parts << " leave together" << interpenetrating(u.volume()) << "\n";
    }
  if (on.assembly)
    for (const Assembly::OverlapPair& p : on.assembly->passing_overlaps)
      out << "  " << p.first << " and " << p.second << " pass through each other" << interpenetrating(p.volume) << "\n";
  if (on.assembly)
    for (const Assembly::SeatedInsert& i : on.assembly->seated_inserts)
      out << "  insert " << i.insert << " stays in " << i.host << " (not taken out)\n";
  if (!result.plan && !how.note.empty()) out << "  " << how.note << "\n";
  print_benches(out, problem, benches, "");
}

}  // namespace apart
