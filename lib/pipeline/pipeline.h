// The pipeline in one place: from an input and typed options to a checked assembly, its
// blocking table and a planning Problem. The command line, the experiment runner, the
// benchmarks and the Python module all go through here, so the order of the stages
// (load -> exclude -> repair -> clearance -> annotations -> table -> problem) lives nowhere else.
//
// Every function validates what it is given and throws InputError with a message naming the
// file (and line, part, solid) for bad input; unsound solids are refused before any geometry
// library sees them. Progress and messages go to the Reporter; nothing is printed.
//
//   apart::PipelineOptions o;
//   o.input.path = "datasets/box-stack/assembly.yaml";
//   o.table.directions = apart::DirectionSet::axes;
//   apart::LoadedProblem loaded = apart::load_problem(o);
//   apart::SolveResult r = apart::solve_and_validate("exact", {}, *loaded.problem, {});
#pragma once

#include "blocking/blocking_table.h"
#include "core/report.h"
#include "model/assembly.h"
#include "pipeline/options.h"
#include "planning/plan.h"
#include "planning/problem.h"

#include <memory>
#include <optional>
#include <string>

namespace apart {

// True for a precedence file or a generated precedence dataset: no geometry, a table straight.
bool is_precedence_input(const InputOptions& input);

// The assembly (YAML, STEP or generated), with exclusions, repairs and clearance applied (in
// that order). Repairs and clearance report what they changed through `report`.
Assembly load_input(const InputOptions& input, const Reporter& report = {});

// A direction file: one direction per line ("x y z", or "x y" in 2D), exact rationals, '#'
// comments. InputError naming the file and line.
std::vector<Vec3> read_direction_file(const std::string& path, int dimension);

// The direction set the options ask for, on this assembly; empty for continuous cells.
std::vector<Vec3> table_directions(const Assembly& assembly, const TableOptions& options, const std::string& where);

// The blocking table: continuous cells (cone engine) when no direction set is given, else the
// asked (or automatic) engine; two-step moves added on request. `where` names the input in errors.
// `memo`: the overlap volumes the input's checks found (the mesh engine's overlap check reuses them).
// `annotations` off: the mesh engine's geometry alone (blocking/table_merge.h merges it first).
BlockingTable build_table(const Assembly& assembly, const TableOptions& options, const std::string& where,
                          const Reporter& report = {}, Engine* engine_used = nullptr, OverlapMemo* memo = nullptr,
                          bool annotations = true);

// The passing reading of a problem loaded with units on the mesh engine (InputOptions::
// overlaps_pass on the same input): its assembly and table, the table from the same engine run
// as the units' (blocking/table_merge.h merges that run's rows into the units'). What `apart
// plan` falls back to where the units leave no plan, at no second engine run.
struct PassingReading {
  Assembly assembly;
  std::shared_ptr<const BlockingTable> table;
};

struct LoadedProblem {
  std::string source;                         // the input's path (or generator)
  std::optional<Assembly> assembly;           // none for precedence inputs
  std::shared_ptr<const BlockingTable> table;
  std::optional<Problem> problem;
  double table_seconds = 0;                   // building the table
  Engine engine = Engine::automatic;          // the engine that built it (automatic: none, a precedence input)
  std::shared_ptr<const PassingReading> passing;  // units on the mesh engine only; else none
};

// The problem of a loaded problem's passing reading (its base chosen again, said): the same
// options (a unit named in fixed, targets or fasteners means its parts), a LoadedProblem of its
// own (without a passing reading). Throws std::logic_error where `loaded` has none.
LoadedProblem passing_problem(const LoadedProblem& loaded, const PipelineOptions& options, const Reporter& report = {});

// A loaded problem again on continuous direction cells (the cone engine, every direction), its
// assembly as loaded: what a bare STEP plan falls back to where the finite directions proved that
// no plan leaves along them (the slanted key leaves between them). LimitError past `seconds`
// (0: none). Throws std::logic_error for a problem with no geometry or with units (the units are
// the mesh engine's reading).
LoadedProblem continuous_problem(const LoadedProblem& loaded, const PipelineOptions& options, double seconds, const Reporter& report = {});

// A solver's plan on a loaded problem, certified by the mesh engine where the table is the cone
// engine's (pipeline/plan_check.h, certify_plan); a proof that no plan exists, by the greedy pass
// (Problem::stuck_residue) where states need not stay connected. Throws CertificationError.
void certify_solution(const LoadedProblem& loaded, const SolveResult& result);

// The whole pipeline. `where` names the caller's source of the options in errors about them (a
// config's "file:line"); empty: the input's path.
LoadedProblem load_problem(const PipelineOptions& options, const std::string& where = "", const Reporter& report = {});

}  // namespace apart
