// NDBG regions: the maximal connected sets of direction cells with one directional blocking graph
// (Wilson and Latombe's NDBG: a region of motions where the graph stays the same). What a user
// reads instead of the cells, which depend on how the sphere was cut: the regions do not (cutting
// a region finer leaves it one region).
#pragma once

#include "blocking/blocking_table.h"

#include <vector>

namespace apart {

struct NdbgRegion {
  int dimension = 0;              // the largest dimension of its cells
  size_t representative = 0;      // a cell of that dimension (the first one)
  std::vector<size_t> cells;      // ascending
};

// Connected through the table's cell incidences, equal in the global blocking of every part.
// Empty when the table has no incidences (a finite direction set).
std::vector<NdbgRegion> ndbg_regions(const BlockingTable& table);

}  // namespace apart
