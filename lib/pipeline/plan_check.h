// A plan read back from a file (apart plan --json), checked against the assembly it is to be
// shown on before anything trusts it (apart explode): a plan made with other options (--exclude
// a nut, say) on this assembly would otherwise be animated through the parts it never saw.
#pragma once

#include "blocking/certify.h"
#include "core/report.h"
#include "model/assembly.h"
#include "planning/plan.h"
#include "planning/plan_file.h"

#include <string>

namespace apart {

// Every step names a part of the assembly, no part leaves twice, no fixed part leaves, and each
// single-move step's part can leave along its exact direction once the steps before it are done
// (exact blocking on the plan's own directions, global scope: nothing still present in its
// way). A two-step move's final direction is not checked (its first move is what frees it).
// Throws InputError naming the plan file and the step.
void check_plan_file(const Assembly& assembly, const PlanFile& plan, const std::string& plan_path, const Reporter& report = {});

// A solver's plan re-checked by the mesh engine at each step's direction (issue 33): the part or
// subassembly that leaves meets none of the parts still present (global scope; threaded and fit
// annotations applied as the table applies them). For plans on the cone engine's tables (the
// continuous cells, or a direction set); the mesh engine's own tables are not checked against
// themselves (`from_mesh_engine`), nor tables without geometry or with two-step moves (their
// first move is no translation along the step's direction). Throws CertificationError naming
// the step. `start`: the parts present before the first step (none: every part; a bench plan's
// subassembly, pipeline/bench_plans.h).
Certificate certify_plan(const Assembly& assembly, const Problem& problem, const Plan& plan, bool from_mesh_engine,
                         const Mask* start = nullptr);

}  // namespace apart
