// The joints stage of loading: what the geometry says of threads, fits, press fits and clips
// (geometry/joints.h) becomes annotations on the assembly, and every annotation is checked to
// join parts that are near each other. The pipeline runs it (pipeline/pipeline.h); the rules are here.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <string>

namespace apart {

class OverlapMemo;

// Before any clearance: the overlaps of tessellated threads and the B-rep's fits are the evidence.
// Each inferred threaded joint becomes a threaded annotation unless one between the same parts is
// stated already; a press fit gives the pressed part the tool "press" unless it has a tool.
// Entries of the file's drop_joints turn joints down by their parts; one that names no inferred
// joint is a mistake (the names of another pair, or a joint the geometry no longer gives).
// With `inserts_stay`, an insert's joint records its seat (Assembly::seated_inserts, merged later
// by pipeline/seated_inserts.h) instead of a fit it would be heated out along.
void add_inferred_joints(Assembly& assembly, const std::string& path, const Reporter& report, OverlapMemo* memo,
                         bool inserts_stay = false);

// A joint holds parts that touch, interpenetrate or nearly so: one between parts further apart
// than the smaller one's own size is a mistake in the annotations. `spread`: how far a clearance
// already applied may have moved them apart. Only annotations from `from` on.
void require_joined_annotations(const Assembly& assembly, const std::string& path, size_t from = 0, const Rational& spread = 0);

}  // namespace apart
