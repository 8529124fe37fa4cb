// Parts merged into one part in place: the units of unexplained overlaps (pipeline/
// overlap_units.h) and inserts left in their host (pipeline/seated_inserts.h). The merged part
// holds every member's solids (in assembly coordinates), is fixed if one was, and takes the first
// member's tool (else the first tool among the others, said where they differ); every name
// elsewhere in the assembly (annotations, targets, subassemblies, seats) moves to the merged
// part, and annotations between two members are dropped (said).
#pragma once

#include "core/report.h"
#include "model/assembly.h"

#include <string>
#include <vector>

namespace apart {

struct PartGroup {
  std::string name;             // of the merged part (a member's own name keeps it)
  std::vector<size_t> members;  // part indices; the merged part takes the first one's place
};

// Groups must not share members. Part indices after the call: members after the first are gone.
void merge_part_groups(Assembly& assembly, const std::vector<PartGroup>& groups, const Reporter& report);

}  // namespace apart
