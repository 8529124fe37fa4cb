// The graph layer between the blocking table and the solvers (issue: precedence), read off the one
// exact table: directional blocking graphs and the NDBG (Wilson), separable subassemblies, the part
// contact graph (Giri 2019), the interference matrix (Giri 2019, Table 1), and Srinivasan & Gadh
// 2000's attributes: mating adjacents, accessibility, disassemblability, removal influence.
#pragma once

#include "blocking/blocking_table.h"
#include "geometry/check_assembly.h"

#include <optional>
#include <string>
#include <vector>

namespace apart {

// A directed graph on parts with labelled arcs.
struct PartGraph {
  std::vector<std::string> names;
  struct Arc {
    size_t from, to;
    std::string label;
  };
  std::vector<Arc> arcs;
  bool directed = true;
};

// DBG of a cell over the `remaining` parts: an arc p -> q when p moving along the cell's
// direction collides with q (q blocks p).
PartGraph directional_blocking_graph(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope);

// Strongly connected components of the DBG, each a set of parts, in order of their smallest part.
std::vector<PartSet> blocking_components(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope);

// The NDBG: the distinct DBGs (over all parts) with the cells that have each.
struct NdbgEntry {
  std::vector<PartSet> blockers;  // per part
  std::vector<size_t> cells;
};
std::vector<NdbgEntry> non_directional_blocking_graph(const BlockingTable& table, Scope scope);

// Every proper non-empty subassembly of `remaining` that can translate away along the cell
// without disturbing the rest and is minimal (no smaller such set inside it): the reach sets of
// the DBG's strongly connected components that are not the whole (Wilson's method).
std::vector<PartSet> separable_subassemblies(const BlockingTable& table, size_t cell, const PartSet& remaining, Scope scope);

// Two-handed feasibility: a split of `remaining` into a subassembly and the rest by one
// translation, if any: the first cell (table order) and its first minimal moving set.
struct TwoHandedSplit {
  size_t cell;
  PartSet moving;
};
std::optional<TwoHandedSplit> two_handed_split(const BlockingTable& table, const PartSet& remaining, Scope scope);

// Giri 2019's part contact graph from exact contacts: an undirected edge per pair in contact,
// labelled with the kind and the measure ("face 120 mm^2", "edge 10 mm", "point").
PartGraph contact_graph(const Assembly& assembly, const AssemblyCheck& check);

// Giri 2019, Table 1: for each part a row per other part and a column per direction of the
// table (x+ x- y+ y- z+ z- when built on the axis directions), 1 where that part obstructs the
// removal of this one along the direction.
struct InterferenceMatrix {
  std::vector<std::string> names, directions;
  std::vector<std::vector<std::vector<int>>> obstructs;  // [part][other][direction]
};
InterferenceMatrix interference_matrix(const BlockingTable& table, Scope scope);
std::string direction_label(const Vec3& d);  // "x+", "z-", or the exact vector

// Srinivasan & Gadh 2000, section 2.2, over the parts still `remaining`:
//   mating adjacents MA_i   the parts in contact with i (from the local blocking and contacts);
//   accessibility AC_i^j    the cells in which i can move relative to j alone (empty when i is
//                           threaded: a threaded annotation blocks i in every cell);
//   disassemblability D_i   i can leave: some cell free of every remaining part (local or global);
//   removal influence RI_i^j  D_i is false, and true once j is removed.
struct SrinivasanAttributes {
  std::vector<PartSet> mating_adjacents;
  std::vector<bool> disassemblable;
  std::vector<PartSet> removal_influence;  // [i]: the j with RI_i^j
};
SrinivasanAttributes srinivasan_attributes(const BlockingTable& table, const PartSet& remaining, Scope scope,
                                           const std::vector<PartSet>& contacts);
std::vector<size_t> accessibility(const BlockingTable& table, size_t part, size_t other, Scope scope);
// The removal influence graph: an arc i -> j when RI_i^j (i becomes removable once j is gone).
PartGraph removal_influence_graph(const BlockingTable& table, const SrinivasanAttributes& attributes, const PartSet& remaining);

// Contact neighbours per part from an exact check (for mating adjacents).
std::vector<PartSet> contact_neighbours(const Assembly& assembly, const AssemblyCheck& check);

}  // namespace apart
