#include "pipeline/input_defaults.h"

#include "blocking/cone_table.h"
#include "core/error.h"

#include "pipeline/option_schema.h"
#include "planning/why_not.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

namespace apart {

const std::vector<std::string>& bare_step_default_keys() {
  static const std::vector<std::string> keys = {"joints", "base", "repair", "clearance", "directions", "overlaps"};
  return keys;
}

std::vector<InputDefault> bare_step_defaults(const std::string& path, const std::function<bool(const std::string&)>& given,
                                             bool planning, bool keeps_connected) {
  const size_t dot = path.rfind('.');
  std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != "step" && ext != "stp") return {};
  for (const std::string& key : bare_step_default_keys())
    if (given(key)) return {};
  std::vector<InputDefault> out = {
      {"joints", {"inferred"}, "joints inferred (threads, fits, rings from names, B-rep fits and overlaps)"},
      {"repair", {"all"}, "every repair (collapsed triangles, caps, fins, pinched vertices and edges, holes)"},
      {"clearance", {}, "a clearance of half the tessellation's largest chord error"},
      {"directions", {"cad+cube"}, "the CAD directions and the 26 of a cube"},
      {"overlaps", {"units"}, "parts that still interpenetrate with no joint to explain it planned as one unit"},
  };
  // Not one of the keys that take charge of the rest: `inserts` given is just itself.
  if (!given("inserts")) out.push_back({"inserts", {"stay"}, "inserts left in the part they are seated in"});
  if (planning) out.insert(out.begin() + 1, {"base", {"auto"}, "the largest part kept as the base"});
  // Nor these: a mechanic's part does not stay in the air, and a gap stated is just itself.
  if (planning && keeps_connected && !given("connected"))
    out.push_back({"connected", {"1"}, "connected states (no step leaves parts floating; where none keeps them, planned again without)"});
  if (planning && keeps_connected && !given("contact_gap"))
    out.push_back({"contact_gap", {}, "parts within the tessellation's chord error of each other touching"});
  return out;
}

void apply_input_defaults(PipelineOptions& options, const std::vector<InputDefault>& defaults) {
  for (const InputDefault& d : defaults) {
    if (d.key == "clearance") {
      options.input.clearance_from_chord_error = true;
      continue;
    }
    if (d.key == "contact_gap") {
      options.input.contact_gap_from_chord_error = true;
      continue;
    }
    find_option_by_key(d.key)->apply(options, d.values, "the defaults for a STEP input");
  }
}

std::string describe_input_defaults(const std::vector<InputDefault>& defaults) {
  std::string text = "defaults for a STEP input: ";
  for (size_t i = 0; i < defaults.size(); ++i) text += (i ? "; " : "") + defaults[i].why;
  return text + ". Giving any of `joints`, `base`, `repair`, `clearance` or a direction option takes charge of them all; `strict` "
                "turns them off";
}

std::vector<std::string> bare_step_solver_params(const std::string& solver) {
  if (solver == "bnb") return {"tool_bound", "travel_bound", "dominance"};
  return {};
}

Rational clearance_for_chord_error(double chord_error) {
  const double half = chord_error / 2;
  if (!(half > 0)) return 0;
  // Two significant digits: half / 10^(k-1) rounded up, for 10^k <= half < 10^(k+1).
  const int k = static_cast<int>(std::floor(std::log10(half)));
  mpz_class scale = 1;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(std::abs(k - 1)));
  const double digits = std::ceil(half / std::pow(10.0, k - 1) * (1 - 1e-12));  // 1e-12: 0.026 stays 26, not 27
  const Rational count(static_cast<long>(digits));
  return k - 1 >= 0 ? Rational(count * scale) : Rational(count / scale);
}

bool allow_subassemblies_after_proof(Problem& problem, const SolveResult& result) {
  if (result.plan || !result.stats.proven_optimal || problem.subassemblies()) return false;
  // Stuck parts that leave together, or (connected states) every part free once but some group
  // always left floating: it may leave with what holds it (the ADXL mount hangs on its plate).
  const bool floating = problem.connected_required() && !problem.never_removable();
  if (!floating && !why_not(problem).together) return false;
  problem.allow_subassemblies(true);
  return true;
}

bool drop_connected_without_plan(Problem& problem, const SolveResult& result) {
  if (result.plan || !problem.connected_required()) return false;
  problem.drop_connected();
  return true;
}

bool pass_overlaps_after_proof(LoadedProblem& loaded, const SolveResult& result, const PipelineOptions& options,
                               const Reporter& report) {
  if (result.plan || !result.stats.proven_optimal || !loaded.passing || !loaded.assembly || loaded.assembly->overlap_units.empty())
    return false;
  report.message("defaults", "no plan with the unexplained overlaps as units (proven): planned again with each pair read as passing "
                             "through the other (neither blocks the other; as `overlaps: pass`; `overlaps: units` keeps the units)");
  loaded = passing_problem(loaded, options, report);
  return true;
}

bool continuous_cells_after_proof(LoadedProblem& loaded, const SolveResult& result, const PipelineOptions& options,
                                  const Reporter& report, double seconds, size_t decomposed_triangles) {
  if (result.plan || !result.stats.proven_optimal || !loaded.assembly || !loaded.table || loaded.table->continuous()) return false;
  if (!loaded.assembly->overlap_units.empty()) {
    report.message("defaults", "no plan along the CAD and cube directions (proven); continuous direction cells not tried: the units of "
                               "unexplained overlaps are the mesh engine's reading");
    return false;
  }
  // The budget is checked between units of work, and a part's exact convex decomposition is one:
  // where touching parts would need one of many triangles, the cells are not tried at all.
  ConeTableOptions cones;
  const Assembly& a = *loaded.assembly;
  for (const Annotation& j : a.annotations)  // a joint's pair is read as blocked everywhere: no pieces for it
    if (explains_overlap(j) && a.find(j.first) && a.find(j.second)) cones.intended_overlaps.emplace_back(*a.find(j.first), *a.find(j.second));
  size_t triangles = 0;
  std::string largest;
  size_t most = 0;
  for (size_t p : parts_to_decompose(a, cones)) {
    size_t own = 0;
    for (const TriangleMesh& m : a.parts[p].placed_solids) own += m.triangles.size();
    triangles += own;
    if (own > most) most = own, largest = a.parts[p].name;
  }
  if (triangles > decomposed_triangles) {
    report.message("defaults", "no plan along the CAD and cube directions (proven); continuous direction cells not tried: touching "
                               "parts would need their exact convex decomposition, " + std::to_string(triangles) + " triangles ('" + largest +
                               "' " + std::to_string(most) + "), which no time limit can stop (`directions: continuous` runs them)");
    return false;
  }
  std::ostringstream budget;
  budget << seconds << " s";
  report.message("defaults", "no plan along the CAD and cube directions (proven): planned again on continuous direction cells, every "
                             "direction (as `directions: continuous`), if they are done within " + budget.str());
  try {
    loaded = continuous_problem(loaded, options, seconds, report);
  } catch (const LimitError&) {
    report.message("defaults", "continuous direction cells not done within " + budget.str() +
                                   ": the answer along the CAD and cube directions stands (`directions: continuous` runs them without a limit)");
    return false;
  }
  return true;
}

}  // namespace apart
