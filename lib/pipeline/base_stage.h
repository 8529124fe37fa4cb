// The base and the units of the problem, before planning: which part stays in place where none is
// fixed, and what names a part that went into a unit mean. The pipeline runs it; the rules are here.
#pragma once

#include "core/report.h"
#include "model/assembly.h"
#include "planning/problem_options.h"

#include <functional>

namespace apart {

// Fixed parts, targets and fasteners named by a part that went into a unit (pipeline/
// overlap_units.h) name the unit: the part cannot stay, go or be inserted without it.
void name_units_in(const Assembly& assembly, ProblemOptions& options, const Reporter& report);

// The base: where no part is fixed, the part of the largest volume (ties: the first by name), kept
// in place with auto_base and named either way, so a plan never leaves the user guessing which
// part stands at the end. Selective plans need none (their targets are what goes).
void choose_base(const Assembly& assembly, ProblemOptions& options, const Reporter& report);

// Six times a part's volume (area in 2D), exact.
Rational six_volume(const Part& part);
// The part of the largest volume among those `among` accepts by index (ties: the first by name);
// null if none.
const Part* largest_part(const Assembly& assembly, const std::function<bool(size_t)>& among);

}  // namespace apart
