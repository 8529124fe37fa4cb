// Can the remaining parts be split by one translation of a subassembly? In one cell, the parts
// and "q blocks p" edges form the directional blocking graph; a set can move away exactly when
// no edge leaves it, so a proper subassembly can move exactly when the graph is not strongly
// connected, and a sink strongly connected component is such a set (Wilson's method).
#pragma once

#include "blocking/blocking_table.h"

#include <optional>

namespace apart {

// A proper, non-empty subset of `remaining` that can translate away along the cell, if any.
std::optional<PartSet> separating_subassembly(const BlockingTable& table, size_t cell, const PartSet& remaining,
                                              Scope scope = Scope::global);

}  // namespace apart
