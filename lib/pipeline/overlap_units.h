// Overlap triage's last class (issue 35): parts that still interpenetrate once the joints are
// inferred and the clearance has absorbed the tessellation's slivers have no joint to explain the
// overlap (modelled interference, a housing simplified through its flange, two alternative
// sensors overlaid). Planned as one unit each: the parts of a connected group of such pairs
// become one part (named by its members joined with '+'), so they leave together and a plan
// comes out; the user can state a joint, --exclude a part, or refuse (--overlaps refuse). One
// more joint is read first: a screw threaded into one part that overlaps another passes through
// that one's hole (a threaded joint of its own, same axis), and is no unit with it.
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <string>

namespace apart {

class OverlapMemo;

// Merges every connected group of unexplained overlapping parts into one part, in place (at the
// first member's index; solids in assembly coordinates, tool and fixed kept, annotations and
// names elsewhere in the assembly renamed, those inside a unit dropped), and records the units in
// Assembly::overlap_units. Reports each unit (stage "overlaps"). Returns how many units.
size_t merge_unexplained_overlaps(Assembly& assembly, const Reporter& report, OverlapMemo* memo);

// The last reading, where the units leave no plan (a bare STEP input's fallback, tools/
// plan_command.cpp): each unexplained pair gets a "pass" annotation (model/assembly.h): neither
// blocks the other in any direction (two alternatives overlaid; a part drawn into another, as the
// Stealthburner bowden module's cable cover is into both plates, that no motion frees). Recorded
// in Assembly::passing_overlaps and reported (stage "overlaps"). Returns how many pairs.
size_t let_unexplained_overlaps_pass(Assembly& assembly, const Reporter& report, OverlapMemo* memo, bool say_each = true);

// The passing reading turned into units: the "pass" annotations go, and each connected group of
// the passing pairs is merged as merge_unexplained_overlaps would (which is exactly this after
// let_unexplained_overlaps_pass). What lets load_problem build one geometric table for both
// readings (blocking/table_merge.h). Returns how many units.
size_t passing_overlaps_into_units(Assembly& assembly, const Reporter& report);

// The unit a part name went into, or the name itself.
std::string unit_of(const Assembly& assembly, const std::string& part);

}  // namespace apart
