#include "pipeline/pipeline.h"
#include "blocking/table_annotations.h"

#include "blocking/certify.h"
#include "blocking/cone_table.h"
#include "blocking/mesh_table.h"
#include "blocking/two_step_moves.h"
#include "core/error.h"
#include "core/input_file.h"
#include "geometry/check_assembly.h"
#include "geometry/clearance.h"
#include "geometry/joints.h"
#include "geometry/proximity.h"
#include "geometry/repair.h"
#include "model/assembly_io.h"
#include "model/check_topology.h"
#include "pipeline/input_defaults.h"
#include "pipeline/overlap_units.h"
#include "blocking/table_merge.h"
#include "blocking/table_annotations.h"
#include "pipeline/seated_inserts.h"
#include "pipeline/contacts_before_clearance.h"
#include "pipeline/base_stage.h"
#include "pipeline/joint_stage.h"
#include "pipeline/stage_timer.h"
#include "pipeline/plan_check.h"
#include "pipeline/assembly_problem.h"
#include "planning/precedence_problem.h"
#include "precedence/and_or.h"
#ifdef APART_WITH_STEP
#include "step/step_import.h"
#endif

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <set>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace apart {
namespace {

std::string lowercase_extension(const std::string& path) {
  std::string ext = path.substr(path.find_last_of('.') + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

std::vector<Vec3> read_direction_file(const std::string& path, int dimension) {
  std::istringstream in(read_input_file(path, "direction file"));
  std::vector<Vec3> out;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::vector<std::string> t;
    for (std::string w; words >> w;) t.push_back(w);
    if (t.empty()) continue;
    if (t.size() != static_cast<size_t>(dimension))
      throw_input_error(path, number, "a direction needs " + std::to_string(dimension) + " numbers");
    Vec3 d{0, 0, 0};
    try {
      for (size_t k = 0; k < t.size(); ++k) d[static_cast<int>(k)] = parse_rational(t[k]);
    } catch (const std::invalid_argument& e) {
      throw_input_error(path, number, e.what());
    }
    if (is_zero(d)) throw_input_error(path, number, "the zero vector is not a direction");
    out.push_back(d);
  }
  if (out.empty()) throw_input_error(path, 0, "no directions in file");
  return out;
}

bool is_precedence_input(const InputOptions& input) {
  if (!input.generator.family.empty()) return is_precedence_family(input.generator.family);
  return is_precedence_file(input.path);
}

namespace {
bool step_geometry_named(const std::string& path) {
  const std::string ext = lowercase_extension(path);
  return (ext == "yaml" || ext == "yml") && std::filesystem::is_regular_file(path) && step_geometry(path).has_value();
}

Assembly load_step(const std::string& path, std::optional<double> deflection, std::optional<double> angular,
                   const std::optional<std::string>& codepage, const std::vector<std::string>& keep_together, const Reporter& report) {
#ifdef APART_WITH_STEP
  StepImportOptions step;
  if (codepage) step.code_page = *codepage;
  step.keep_together = keep_together;
  step.linear_deflection = deflection.value_or(InputOptions::kDefaultDeflection);
  step.angular_deflection = angular.value_or(InputOptions::kDefaultAngular);
  step.report = report;
  StageTimer timer(report, "import");
  return import_step(path, step);
#else
  throw_input_error(path, 0, "this build of apart has no STEP support (APART_WITH_STEP=OFF)");
#endif
}
}  // namespace

Assembly load_input(const InputOptions& options, const Reporter& report) {
  const std::string ext = lowercase_extension(options.path);
  Assembly assembly;
  bool infer = options.infer_joints;
  std::optional<GeneratedGeometry> generated;
  if (!options.generator.family.empty()) {
    assembly = generate_assembly(options.generator, options.path);
  } else if ((ext == "yaml" || ext == "yml") && std::filesystem::is_regular_file(options.path) &&
             (generated = generated_geometry(options.path))) {
    assembly = generate_assembly({generated->family, generated->params}, options.path);
    assembly.source = options.path;
  } else if (ext == "step" || ext == "stp") {
    assembly = load_step(options.path, options.deflection, options.angular, options.codepage, options.keep_together, report);
  } else if (std::optional<StepGeometry> over = (ext == "yaml" || ext == "yml") && std::filesystem::is_regular_file(options.path)
                                                     ? step_geometry(options.path)
                                                     : std::nullopt) {
    // An assembly file over a STEP file: its geometry imported, then its annotations applied.
    // The flags' tessellation wins over the file's; its excluded parts join the flags'.
    std::vector<std::string> keep = over->keep_together;  // the file's and the flags'
    keep.insert(keep.end(), options.keep_together.begin(), options.keep_together.end());
    assembly = load_step(over->file, options.deflection ? options.deflection : over->deflection,
                         options.angular ? options.angular : over->angular, options.codepage ? options.codepage : over->codepage, keep,
                         report);
    annotate_step_assembly(assembly, options.path, report);
    assembly.source = options.path;
    exclude_parts(assembly, over->exclude);
    infer = infer || over->infer_joints;
  } else if (!options.keep_together.empty()) {
    throw_input_error(options.path, 0, "keep_together names subassemblies of a STEP file; this input is no STEP file (nor an "
                                       "assembly file over one)");
  } else if (std::filesystem::is_directory(options.path)) {
    assembly = load_mesh_folder(options.path, report);
  } else if (is_precedence_file(options.path)) {
    throw_input_error(options.path, 0, "a precedence file holds no geometry: this needs an assembly file, a STEP file or a folder of meshes "
                                       "(plan, ndbg and most precedence graphs take precedence files)");
  } else {
    assembly = load_assembly(options.path, report);
  }
  exclude_parts(assembly, options.exclude);
  std::vector<std::string> repairs = assembly.repairs;
  repairs.insert(repairs.end(), options.repair.begin(), options.repair.end());
  if (!repairs.empty()) {
    RepairOptions repair;
    try {
      repair = parse_repairs(repairs);
    } catch (const std::invalid_argument& e) {
      throw_input_error(options.path, 0, e.what());
    }
    StageTimer timer(report, "repair");
    for (const std::string& line : repair_assembly(assembly, repair).lines) report.message("repair", line);
    assembly.repairs = repairs;
  }
  if (!infer && !assembly.dropped_joints.empty())
    throw_input_error(options.path, assembly.dropped_joints.front().line,
                      "drop_joints leaves out inferred joints, and none are inferred: add `joints: inferred`");
  if (infer) add_inferred_joints(assembly, options.path, report, options.overlap_memo.get(), options.inserts_stay);
  require_joined_annotations(assembly, options.path);
  std::optional<Rational> clearance = options.clearance;
  if (!clearance && assembly.clearance) {
    clearance = assembly.clearance;
    if (*clearance < 0) throw_input_error(options.path, 0, "clearance must not be negative");
  }
  assembly.clearance.reset();
  if (!clearance && options.clearance_from_chord_error && assembly.chord_error > 0) {
    clearance = clearance_for_chord_error(assembly.chord_error);
    report.message("defaults", "clearance " + format_rational(*clearance) + " mm: half the tessellation's largest chord error (" +
                                   std::to_string(assembly.chord_error) + " mm), so that two mating faces tessellated apart do not overlap");
  }
  if (clearance && options.contacts_before_clearance) {
    StageTimer timer(report, "contacts");
    assembly.touching_before_clearance = touching_pairs(assembly);
  }
  if (clearance) {
    StageTimer timer(report, "clearance");
    ClearanceReport applied;
    try {
      applied = apply_clearance(assembly, *clearance);
    } catch (const std::invalid_argument& e) {
      throw_input_error(options.path, 0, e.what());
    }
    for (const std::string& line : applied.reduced) report.message("clearance", line);
  }
  std::optional<Rational> contact_gap = options.contact_gap;
  if (!contact_gap && options.contact_gap_from_chord_error && options.contacts_before_clearance && clearance && assembly.dimension == 3) {
    contact_gap = 4 * *clearance;
    report.message("defaults", "contact gap " + format_rational(*contact_gap) + " mm: parts within the tessellation's chord error of "
                               "each other count as touching (twice it after the clearance)");
  }
  if (contact_gap) {  // after the clearance: the gap is measured on the solids planned with
    if (assembly.dimension != 3) throw_input_error(options.path, 0, "a contact gap is measured between 3D solids; this assembly is 2D");
    StageTimer timer(report, "contacts");
    size_t added = 0;
    const auto within = parts_within(assembly, *contact_gap);
    for (const auto& [p, q] : within) {
      const std::pair<std::string, std::string> names{assembly.parts[p].name, assembly.parts[q].name};
      if (std::find(assembly.touching_before_clearance.begin(), assembly.touching_before_clearance.end(), names) !=
          assembly.touching_before_clearance.end())
        continue;
      assembly.touching_before_clearance.push_back(names);
      ++added;
    }
    assembly.contact_gap = contact_gap;
    report.message("contacts", std::to_string(within.size()) + " part pairs within the contact gap " +
                                   format_rational(*contact_gap) + " count as in contact" +
                                   (clearance ? " (" + std::to_string(added) + " beyond those that touched before the clearance)" : ""));
  }
  if (options.inserts_stay) {  // after the clearance (the insert's own overlaps were classified), before the units
    StageTimer timer(report, "inserts");
    seat_inserts(assembly, report);
  }
  if (options.overlaps_as_units || options.overlaps_pass) {  // last: after the joints explained some and the clearance absorbed the slivers
    StageTimer timer(report, "overlaps");
    if (options.overlaps_pass) let_unexplained_overlaps_pass(assembly, report, options.overlap_memo.get(), options.say_passing);
    else merge_unexplained_overlaps(assembly, report, options.overlap_memo.get());
  }
  return assembly;
}

std::vector<Vec3> table_directions(const Assembly& assembly, const TableOptions& o, const std::string& where) {
  switch (o.directions) {
    case DirectionSet::continuous: return {};
    case DirectionSet::axes: return axis_directions(assembly.dimension);
    case DirectionSet::cube: return cube_directions(assembly.dimension);
    case DirectionSet::file: return read_direction_file(o.directions_file, assembly.dimension);
    case DirectionSet::given:
      if (o.given.empty()) throw_input_error(where, 0, "an empty direction set");
      return o.given;
    case DirectionSet::cad_and_cube:  // the cube's and the CAD ones: the set continuous cells are certified at
      return probe_directions(assembly);
    case DirectionSet::cad:
      if (assembly.candidate_directions.empty()) {
        const std::string ext = lowercase_extension(where);
        if (ext == "step" || ext == "stp" || step_geometry_named(where))  // a STEP model whose faces are all free-form
          throw_input_error(where, 0, "no candidate directions: this STEP model has no planar faces shared by two parts and no "
                                      "cylinder or cone axes (free-form B-spline faces say none); give `directions: axes`, "
                                      "`directions: cube`, `directions: FILE`, or `directions: continuous`");
        throw_input_error(where, 0, "no candidate directions: an assembly file has them only under 'directions' (a STEP "
                                    "file has its axes and shared plane normals); give `directions: axes`, `directions: cube` or `directions: FILE`");
      }
      return assembly.candidate_directions;
  }
  return {};
}

namespace {
// The cone engine refuses interpenetrating pieces itself; the mesh engine compares faces that face
// each other along a direction and would let a part slide out of another it overlaps (the two
// boxes of tests/tools/overlapping.yaml both left along +x). So before it: the exact check, overlaps
// only (intended ones, of threads and fits, pass; defective solids are the engine's to refuse).
void require_no_overlaps(const Assembly& assembly, const std::string& where, const Reporter& report, OverlapMemo* memo) {
  require_sound_solids(assembly, assembly.source);  // the engine's own refusal first: an open solid is the first thing to mend
  CheckOptions check;
  check.contacts = false;
  check.within_parts = false;  // blocking takes a part's union of solids: no refusal to make
  check.report = report;
  check.memo = memo;
  std::string pairs;
  size_t count = 0;
  for (const Finding& f : check_assembly(assembly, check).findings) {
    if (f.defect == Defect::overlap && count++ < 4) pairs += (pairs.empty() ? "'" : "; '") + f.part + "' " + f.detail;
    // Not refused (the shipped starter motor's casing cuts itself at the default 0.5 mm), but said:
    // the engine reads such a boundary as given, so blocking right there is the tessellation's.
    if (f.defect == Defect::self_intersection)
      report.message("check", "part '" + f.part + "' solid " + std::to_string(f.solid) + " cuts itself (" + f.detail + ") at " + f.where +
                                  ": blocking reads its boundary as tessellated; a finer tessellation (deflection) may mend it");
  }
  if (count == 0) return;
  throw_input_error(where, 0, std::to_string(count) + " overlapping part pair" + (count == 1 ? "" : "s") + " (" + pairs +
                                  (count > 4 ? "; ..." : "") +
                                  "): between interpenetrating solids no direction is known to be free. Give a clearance for "
                                  "tessellation overlaps (`clearance: C`), state an intended one ({fit: [part, seat], axis: [x, y, z]} or "
                                  "{threaded: [screw, part]}), or leave a part out (`exclude: NAME`); apart inspect lists every overlap");
}
}  // namespace

BlockingTable build_table(const Assembly& assembly, const TableOptions& o, const std::string& where, const Reporter& report,
                          Engine* engine_used, OverlapMemo* memo, bool annotations) {
  // The engines refuse unsound solids themselves (require_sound_solids); overlaps the cone engine
  // refuses itself, the mesh engine after the exact check (require_no_overlaps).
  std::vector<Vec3> directions = table_directions(assembly, o, where);
  if (o.directions == DirectionSet::cad_and_cube && assembly.candidate_directions.empty())
    report.message("directions", "no CAD directions in this model (a STEP file's free-form faces give none; an assembly file "
                                 "has them under 'directions'): the 26 cube directions alone");
  Engine engine = o.engine;
  if (engine == Engine::automatic) engine = directions.empty() ? Engine::cones : Engine::meshes;
  if (engine == Engine::meshes && directions.empty())
    throw_input_error(where, 0, "the mesh engine needs a finite direction set (`directions: axes`, `directions: cube` or `directions: FILE`)");
  if (engine_used) *engine_used = engine;
  if (o.two_step && (directions.empty() || assembly.dimension != 3))
    throw_input_error(where, 0, "two-step moves need a 3D assembly and a direction set (`directions: axes`, `directions: cube`, `directions: FILE`, `directions: cad`)");
  const double limit = o.memory_limit_mib > 0 ? o.memory_limit_mib * 1024 * 1024 : default_memory_limit_bytes();
  MeshTableOptions mesh;
  mesh.report = report;
  mesh.memory_limit_bytes = limit;
  mesh.annotations = annotations;
  ConeTableOptions cones;
  cones.memory_limit_bytes = limit;
  cones.report = report;
  if (o.cell_seconds > 0)
    cones.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.cell_seconds));
  if (engine == Engine::meshes) require_no_overlaps(assembly, where, report, memo);
  if (engine == Engine::cones && std::any_of(assembly.annotations.begin(), assembly.annotations.end(), [](const Annotation& a) { return explains_overlap(a); })) {
    // The interpenetrating pairs a joint explains: the cone engine reads them as blocked
    // everywhere, then the joint (the mesh engine reads their material its own way, so the
    // certificate leaves them to the joint); the exact volumes from the memo where the joint stage
    // found them.
    CheckOptions check;
    check.contacts = false, check.within_parts = false, check.memo = memo;
    for (const Overlap& o : check_assembly(assembly, check).overlaps)
      if (o.intended) cones.intended_overlaps.emplace_back(o.first, o.second);
  }
  // Continuous cells are probed at the cube's and the CAD directions, and the probes' graphs
  // certified by the mesh engine at once (blocking/certify.h): what every verdict over all cells
  // is cross-checked on.
  const bool probe = engine == Engine::cones && directions.empty() && o.certify;
  if (probe) cones.probes = probe_directions(assembly);
  BlockingTable table = engine == Engine::cones ? build_cone_table(assembly, directions, nullptr, cones)
                                                : build_mesh_table(assembly, directions, mesh);
  if (probe && certifiable(assembly, table)) {
    const Certificate c = certify_probes(assembly, table);
    char took[32];
    std::snprintf(took, sizeof took, "%.2f s", c.seconds);
    report.message("certificate", "the continuous cells' blocking graphs at " + std::to_string(c.probes) +
                                      " cube and CAD directions are the mesh engine's (" + took + ")");
  }
  for (const Annotation* a : axes_without_cells(table, assembly))
    report.message("joints", a->kind + " [" + a->first + ", " + a->second + "] " +
                                 (a->kind == "fit" ? "slides out along " : "unscrews along ") + direction_text(*a->axis) +
                                 ", which is no direction here: '" + a->first + "' stays blocked by '" + a->second +
                                 "' (`directions: cad` has the CAD axes; `directions: FILE` can add it)");
  return o.two_step ? with_two_step_moves(table, assembly) : table;
}

LoadedProblem load_problem(const PipelineOptions& options, const std::string& where, const Reporter& report) {
  const InputOptions& input = options.input;
  const std::string& named = where.empty() ? input.path : where;
  LoadedProblem out;
  out.source = input.path;
  if (is_precedence_input(input)) {
    if (!options.threaded.empty()) throw_input_error(named, 0, "threaded annotations need geometry, not a precedence file");
    if (input.contact_gap) throw_input_error(named, 0, "a contact gap needs geometry, not a precedence file");
    PrecedenceModel model = input.generator.family.empty() ? load_precedence(input.path) : generate_precedence(input.generator, named);
    out.table = model.table;
    try {
      out.problem.emplace(make_problem(model, options.problem));
    } catch (const InputError& e) {
      if (where.empty()) throw;
      throw_input_error(where, 0, e.what());
    }
    return out;
  }
  InputOptions input_with_contacts = input;
  input_with_contacts.contacts_before_clearance = options.problem.connected;
  if (!input_with_contacts.overlap_memo) input_with_contacts.overlap_memo = std::make_shared<OverlapMemo>();
  if (input.contact_gap && !options.problem.connected)
    throw_input_error(named, 0, "a contact gap applies to connected states: give `connected` as well");
  // Units on the mesh engine: the passing reading is loaded, and the units made from it, so that
  // one engine run gives both tables (the units' rows merged, blocking/table_merge.h): the plan's
  // fallback to the passing reading costs no second run.
  const bool shared = input.overlaps_as_units && !input.overlaps_pass && options.table.engine != Engine::cones &&
                      options.table.directions != DirectionSet::continuous && !options.table.two_step;
  if (shared) {
    input_with_contacts.overlaps_as_units = false;
    input_with_contacts.overlaps_pass = true;
    input_with_contacts.say_passing = false;
  }
  Assembly assembly = load_input(input_with_contacts, report);
  const size_t stated = assembly.annotations.size();
  for (const auto& [screw, part] : options.threaded) {
    for (const std::string& n : {screw, part})
      if (!assembly.find(n)) throw_input_error(named, 0, "threaded names unknown part '" + n + "'");
    if (screw == part) throw_input_error(named, 0, "threaded [" + screw + ", " + part + "]: a part cannot be threaded into itself");
    assembly.annotations.push_back({"threaded", screw, part, 0});
  }
  // After the clearance, which moved each solid's faces in by up to its value.
  require_joined_annotations(assembly, named, stated, 2 * assembly.clearance.value_or(Rational(0)));
  std::optional<Assembly> passing;
  if (shared) {
    passing = assembly;
    passing_overlaps_into_units(assembly, report);
  }
  ProblemOptions problem_options = options.problem;
  name_units_in(assembly, problem_options, report);
  choose_base(assembly, problem_options, report);
  auto start = std::chrono::steady_clock::now();
  if (passing && !assembly.overlap_units.empty()) {
    BlockingTable geometric =
        build_table(*passing, options.table, input.path, report, &out.engine, input_with_contacts.overlap_memo.get(), false);
    auto passing_table = std::make_shared<BlockingTable>(geometric);
    apply_annotations(*passing_table, *passing);
    std::vector<std::vector<size_t>> groups;  // the units' parts, each as the passing reading's parts
    std::vector<std::string> names;
    for (const Part& p : assembly.parts) {
      names.push_back(p.name);
      const Assembly::OverlapUnit* unit = assembly.unit_named(p.name);
      std::vector<size_t> members;
      for (const std::string& member : unit ? unit->parts : std::vector<std::string>{p.name})
        members.push_back(*passing->find(member));
      groups.push_back(std::move(members));
    }
    BlockingTable units = merge_table_parts(geometric, groups, names);
    apply_annotations(units, assembly);
    out.table = std::make_shared<const BlockingTable>(std::move(units));
    out.passing = std::make_shared<const PassingReading>(PassingReading{std::move(*passing), std::move(passing_table)});
  } else {
    out.table = std::make_shared<const BlockingTable>(
        build_table(assembly, options.table, input.path, report, &out.engine, input_with_contacts.overlap_memo.get()));
  }
  out.table_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  try {
    out.problem.emplace(make_problem(assembly, out.table, problem_options));
  } catch (const InputError& e) {
    // Fixed, target and tool names come from the caller's options: name where they were given.
    if (where.empty()) throw;
    throw_input_error(where, 0, e.what());
  }
  out.assembly = std::move(assembly);
  return out;
}

LoadedProblem passing_problem(const LoadedProblem& loaded, const PipelineOptions& options, const Reporter& report) {
  if (!loaded.passing) throw std::logic_error("passing_problem: this problem was loaded without a passing reading");
  LoadedProblem out;
  out.source = loaded.source;
  out.assembly = loaded.passing->assembly;
  out.table = loaded.passing->table;
  out.engine = loaded.engine;
  out.table_seconds = loaded.table_seconds;
  ProblemOptions problem_options = options.problem;
  for (std::vector<std::string>* names : {&problem_options.fixed, &problem_options.targets, &problem_options.fasteners}) {
    std::vector<std::string> members;  // a unit named by its joined name means its parts now
    for (const std::string& name : *names) {
      if (const Assembly::OverlapUnit* unit = loaded.assembly->unit_named(name)) members.insert(members.end(), unit->parts.begin(), unit->parts.end());
      else members.push_back(name);
    }
    *names = std::move(members);
  }
  choose_base(*out.assembly, problem_options, report);
  out.problem.emplace(make_problem(*out.assembly, out.table, problem_options));
  return out;
}

LoadedProblem continuous_problem(const LoadedProblem& loaded, const PipelineOptions& options, double seconds, const Reporter& report) {
  if (!loaded.assembly || !loaded.problem) throw std::logic_error("continuous_problem: a problem loaded from geometry is needed");
  if (!loaded.assembly->overlap_units.empty()) throw std::logic_error("continuous_problem: units are the mesh engine's");
  LoadedProblem out;
  out.source = loaded.source;
  out.assembly = loaded.assembly;
  TableOptions table = options.table;
  table.directions = DirectionSet::continuous;
  table.engine = Engine::cones;
  table.two_step = false;
  table.cell_seconds = seconds;
  const auto start = std::chrono::steady_clock::now();
  out.table = std::make_shared<const BlockingTable>(build_table(*out.assembly, table, loaded.source, report, &out.engine));
  out.table_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ProblemOptions problem_options = options.problem;
  choose_base(*out.assembly, problem_options, {});  // as when loaded (said then)
  out.problem.emplace(make_problem(*out.assembly, out.table, problem_options));
  return out;
}

void certify_solution(const LoadedProblem& loaded, const SolveResult& result) {
  // "Proven infeasible" re-checked by a path that shares nothing with the solvers' searches: the
  // greedy pass (remove any part that can leave, until none can) empties every target exactly when
  // a plan of single steps exists, since removing parts never blocks another. Where it does, the
  // proof was wrong. (Connected states break that monotony: not checked there.)
  if (!result.plan && result.stats.proven_optimal && loaded.problem && !loaded.problem->connected_required()) {
    const Problem& p = *loaded.problem;
    if (!(p.stuck_residue() & p.targets()))
      throw CertificationError("the solver proved that no plan exists, but every part to remove leaves one at a time when any part "
                               "free to leave is taken out in turn: the proof is wrong (a bug in apart)");
  }
  if (!result.plan || !loaded.assembly || !loaded.problem) return;
  certify_plan(*loaded.assembly, *loaded.problem, *result.plan, loaded.engine == Engine::meshes);
}

}  // namespace apart
