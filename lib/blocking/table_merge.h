// A blocking table whose parts are unions of another table's parts (the units of unexplained
// overlaps, pipeline/overlap_units.h), without running an engine again. Along a translation a
// union collides with X exactly when one of its members does, and X with the union exactly when
// with one of them; contacts likewise. So each row is the OR of its members' rows, read through
// the new indices, and a union's own members never block it. Exact; single translations only (a
// two-step cell's path is not the union of its members' paths: refused). Annotations are not
// re-read: the caller applies those of the merged assembly to the result.
#pragma once

#include "blocking/blocking_table.h"

#include <string>
#include <vector>

namespace apart {

// New part k is the union of old parts groups[k] (every old part in exactly one group), named
// names[k]. Cells, incidences and probes carry over. Throws std::invalid_argument on a group list
// that is no partition, or on two-step cells.
BlockingTable merge_table_parts(const BlockingTable& table, const std::vector<std::vector<size_t>>& groups,
                                std::vector<std::string> names);

}  // namespace apart
