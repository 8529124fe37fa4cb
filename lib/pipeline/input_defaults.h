// Defaults that fit a bare STEP input (issue 35): a CAD user runs `apart plan FILE.step` with no
// options and expects what the real-CAD walkthrough needed five options for. For a STEP file
// given on its own (not through an assembly file, which states its own settings) and none of
// the options below given, plan and ndbg take: joints inferred (geometry/joints.h), the largest
// part kept as the base (plan), every repair, a clearance of half the tessellation's largest
// chord error, and the CAD directions with the cube's (DirectionSet::cad_and_cube: continuous
// cells do not finish on tessellated CAD yet); for plan, with a solver that keeps them, connected
// states with parts within the chord error touching. Giving any of the first five takes charge of them all (an
// explicit command line means what it says, as scripts and the paper's figures rely on);
// --strict turns them off. Configs never get them: their settings are their own.
#pragma once

#include "pipeline/options.h"
#include "pipeline/pipeline.h"
#include "planning/plan.h"
#include "planning/problem.h"

#include <functional>
#include <string>
#include <vector>

namespace apart {

struct InputDefault {
  std::string key;                  // the option's config key (pipeline/option_schema.h)
  std::vector<std::string> values;  // as the option would be written
  std::string why;                  // for people
};

// The defaults for `path`, none when it is no STEP file or `given` says an option of the set was
// given. `planning`: the command plans (the base and connected states are planning options);
// `keeps_connected`: its solver keeps states connected (a solver that plans by its own rules,
// the genetic algorithm or wave propagation, gets no connected states).
std::vector<InputDefault> bare_step_defaults(const std::string& path, const std::function<bool(const std::string&)>& given,
                                             bool planning, bool keeps_connected = true);

// The config keys of the set: giving any of them turns the defaults off.
const std::vector<std::string>& bare_step_default_keys();

// Applies them to `options` through the option schema (the clearance as a flag: its value is
// known only once the tessellation is).
void apply_input_defaults(PipelineOptions& options, const std::vector<InputDefault>& defaults);

// One block for people: "defaults for a STEP input: ...; --strict turns them off".
std::string describe_input_defaults(const std::vector<InputDefault>& defaults);

// A bare STEP input's search (`apart plan`, the benchmarks): the time limit unless a time or node
// limit is given: with the bounds below, the shared real products that are not proven within it
// are not within 60 s either (the 33-part toolhead), and a whole run stays near 20 s.
constexpr double kBareStepSeconds = 15;

// The solver parameters a bare STEP input's plan takes unless given: for bnb its bounds beyond
// Costa 2018 (off elsewhere: the paper's tables count the paper's search). Measured on the shared
// products: as1 proven in 0.07 s (20 s without), the Hall-effect endstop board in 0.12 s and the
// Daylight board in 0.007 s (neither within 60 s without). None for other solvers.
std::vector<std::string> bare_step_solver_params(const std::string& solver);

// After a bare STEP input's search proved that no plan of single parts exists: whether a group of
// the parts left stuck leaves in one piece, and then subassembly steps are allowed on `problem`
// (plan again: the Bambu hotend's heater block, nozzle and thermistor leave its heatsink only
// together, as a mechanic takes the hot end out whole). With connected states, also where each
// part could leave but some step always leaves a group floating: the group may leave with what
// holds it (the ADXL mount, which hangs on the strain-relief plate, leaves with its board). False,
// and nothing changed, otherwise.
bool allow_subassemblies_after_proof(Problem& problem, const SolveResult& result);

// After a bare STEP input's search found no plan that keeps every state connected (with every
// other fallback tried), proven or within its budget: connected states are dropped from
// `problem`, to plan again (a step may then leave parts floating: a mechanic holds them; a search
// that keeps them can end in more dead ends than one that does not, and a plan must come out).
// False, and nothing changed, where a plan was found or states need not stay connected.
bool drop_connected_without_plan(Problem& problem, const SolveResult& result);

// After a bare STEP input's search proved that no plan exists with the units of unexplained
// overlaps: `loaded` becomes its passing reading (pipeline.h, passing_problem: each such pair read
// as passing through the other, from the same engine run), to plan again. False, and nothing
// changed, where there is no proof, no unit, or no passing reading.
bool pass_overlaps_after_proof(LoadedProblem& loaded, const SolveResult& result, const PipelineOptions& options,
                               const Reporter& report = {});

// The continuous cells' budget where a bare STEP input's finite directions proved that no plan
// leaves along them: the slanted key's cells take 0.1 s, as1's 15 s; a product whose cells take
// longer keeps the finite answer, said.
constexpr double kBareStepCellSeconds = 30;
// ... and the triangles of touching non-convex parts that would need their exact convex
// decomposition (blocking/cone_table.h, parts_to_decompose: it cannot be stopped midway; the
// toolhead's 1,550 pieces took 24 s), beyond which the cells are not tried.
constexpr size_t kBareStepDecomposedTriangles = 4000;

// After a bare STEP input's search proved that no plan leaves along its finite directions (the
// CAD and cube ones; a part may leave between them, as the slanted key does): `loaded` becomes
// the same assembly on continuous direction cells (pipeline.h, continuous_problem), to plan
// again, said. False, and nothing changed, where the table is continuous already, there is no
// proof, the parts include units (the mesh engine's reading of an unexplained overlap), touching
// parts would need a convex decomposition of more than `decomposed_triangles`, or the
// cells are not done within `seconds` (said: the answer along the finite directions
// stands).
bool continuous_cells_after_proof(LoadedProblem& loaded, const SolveResult& result, const PipelineOptions& options,
                                  const Reporter& report = {}, double seconds = kBareStepCellSeconds,
                                  size_t decomposed_triangles = kBareStepDecomposedTriangles);

// Half of the chord error, rounded up to two significant digits (0.051417 -> 0.026).
Rational clearance_for_chord_error(double chord_error);

}  // namespace apart
