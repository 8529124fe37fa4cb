// The options of the pipeline as plain typed values: what to load, how to build the blocking
// table, and the planning problem. The command line and experiment configs fill them through
// one schema (pipeline/option_schema.h); C++ and Python callers may fill them directly.
#pragma once

#include "core/rational.h"
#include "core/vector.h"
#include "pipeline/generators.h"
#include "planning/problem_options.h"

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace apart {

class OverlapMemo;  // geometry/check_assembly.h

// Loading: an assembly file (YAML), a STEP file, a precedence file, or a generated dataset.
struct InputOptions {
  std::string path;                   // the file; for a generated dataset, where it was asked for
  GeneratorConfig generator;          // a generated dataset instead of a file (family empty: none)
  std::optional<Rational> clearance;  // overrides the file's clearance
  std::vector<std::string> exclude;   // parts left out, with their annotations
  std::vector<std::string> repair;    // repairs added to the file's: collapsed, caps, fins, pinches, holes, all
  bool infer_joints = false;          // add the joints inferred from names, B-rep fits and overlaps (geometry/joints.h)
  std::vector<std::string> keep_together;  // STEP subassemblies imported as one rigid part each (step/step_import.h)
  // Where a clearance is applied, record which parts touched before it (connected states need
  // them: the clearance takes the contacts away). Set by load_problem when they are asked for.
  bool contacts_before_clearance = false;
  // Connected states: parts within this exact distance of each other (after any clearance) count
  // as in contact too (geometry/proximity.h). Only with ProblemOptions::connected.
  std::optional<Rational> contact_gap;
  // STEP tessellation (chordal tolerance in mm, angle in radians); unset: the assembly file's
  // (one over a STEP file may say), else kDefaultDeflection and kDefaultAngular.
  std::optional<double> deflection, angular;
  // STEP: the code page of names written outside STEP's escapes (model/step_code_page.h); unset:
  // the assembly file's, else utf8.
  std::optional<std::string> codepage;
  // Exact overlap volumes shared by the checks of one run (geometry/check_assembly.h): the joint
  // inference's, then inspect's or the one before the mesh engine. None: each check computes.
  std::shared_ptr<OverlapMemo> overlap_memo;
  // STEP input without a clearance: half the tessellation's largest chord error (Assembly::
  // chord_error), rounded up to two significant digits. The default for a bare STEP input.
  bool clearance_from_chord_error = false;
  // Connected states on a STEP input without a contact gap: parts within the tessellation's chord
  // error of each other count as in contact (a modelled gap of 0.006 mm between a board and its
  // standoff is none to a mechanic), taken after the clearance as twice the chord error (four
  // times the clearance: each face moved by up to half of it). The default for a bare STEP input.
  bool contact_gap_from_chord_error = false;
  // Parts that still interpenetrate after the joints and the clearance, with no joint to explain
  // it, are planned as one unit each (pipeline/overlap_units.h) instead of refused. The default
  // for a bare STEP input.
  bool overlaps_as_units = false;
  // Instead: such pairs read as passing through each other (neither blocks the other anywhere;
  // a "pass" annotation each). What a bare STEP input's plan falls back to where the units leave
  // no plan (tools/plan_command.cpp).
  bool overlaps_pass = false;
  bool say_passing = true;  // off: the passing pairs are not reported one by one (load_problem reads them as units then)
  // Inserts (named so, seated by an inferred or stated fit) stay in their host instead of being
  // planned out (pipeline/seated_inserts.h). The default for a bare STEP input.
  bool inserts_stay = false;
  static constexpr double kDefaultDeflection = 0.5, kDefaultAngular = 0.5;
};

// Which directions the blocking table covers.
enum class DirectionSet {
  continuous,  // every direction: exact cells on the sphere (cone engine)
  axes,        // the six axis directions (four in 2D)
  cube,        // the 26 directions of a cube (eight in 2D)
  cad,         // the model's candidate directions (STEP B-rep axes and normals, or the file's)
  cad_and_cube,  // the cube's and those (blocking/certify.h, probe_directions): a bare STEP input's default, never empty
  file,        // a direction file (TableOptions::directions_file)
  given,       // TableOptions::given, set by a caller
};
const char* direction_set_name(DirectionSet set);

enum class Engine {
  automatic,  // cones for continuous cells, meshes for a direction set
  cones,      // convex pieces and Minkowski cones (any direction set)
  meshes,     // projections of the meshes (finite direction sets only)
};
const char* engine_name(Engine engine);

struct TableOptions {
  DirectionSet directions = DirectionSet::continuous;
  std::string directions_file;  // for DirectionSet::file: one "x y z" per line, exact rationals
  std::vector<Vec3> given;      // for DirectionSet::given
  Engine engine = Engine::automatic;
  bool two_step = false;        // add two-step moves (Giri 2019 rules 1 and 4; a 3D direction set)
  double memory_limit_mib = 0;  // refuse a blocking table larger than this (0: 3/4 of the machine's memory)
  // Continuous cells: probe them at the cube and CAD directions and certify those graphs by the
  // mesh engine (blocking/certify.h). Always on for users; off only to measure its cost.
  bool certify = true;
  // Continuous cells: give up (LimitError) past this many seconds; 0: no limit. Not an option of
  // its own: the bare STEP plan's fallback to continuous cells sets it (pipeline.h).
  double cell_seconds = 0;
};

// Everything from an input to a Problem.
struct PipelineOptions {
  InputOptions input;
  TableOptions table;
  ProblemOptions problem;
  // `threaded` annotations added to the assembly before its table is built: (screw, part).
  std::vector<std::pair<std::string, std::string>> threaded;
};

}  // namespace apart
