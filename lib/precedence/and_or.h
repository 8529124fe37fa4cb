// AND/OR precedence, the form solvers query: for every part the minimal blocker families (the
// part is removable exactly when the remaining set misses one family), each with the directions
// it then leaves along; and a precedence file that states such relations directly, loaded into
// the same BlockingTable, so examples a paper gives only as relations run through the same
// solvers.
//
// Precedence file (YAML; unknown keys, parts and directions are errors with file and line):
//
//   precedence: 1                         # marks the file (format version)
//   parts: [a, b, c]
//   fixed: [c]                            # optional
//   tools: {a: gripper, b: screwdriver}   # optional
//   fasteners: [b]                        # optional: screws, bolts, pins (Srinivasan 2000, sec. 4)
//   targets: [a]                          # optional: the selective-disassembly targets by default
//   points: {a: [0, 0, 0.1]}              # optional reference points, metres (default origin)
//   directions: {up: [0, 0, 1], x: [1, 0, 0]}
//   removal:                              # every part that is not fixed needs an entry
//     a: [{after: [b], along: [up]}]      # a leaves along up once b is gone
//     b: [{after: [], along: [up, x]}]    # b is free along up and x
//
// Along a direction no entry of the part lists, every other part blocks it. A direction may
// appear in one entry per part only (one blocker set per direction, as in a geometric table).
#pragma once

#include "blocking/blocking_table.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace apart {

struct BlockerFamily {
  PartSet blockers;
  std::vector<size_t> cells;  // every cell whose blocker set is exactly this family
};

// Per part, the minimal blocker sets over all cells (inclusion-minimal, in order of first cell).
std::vector<std::vector<BlockerFamily>> and_or_precedence(const BlockingTable& table, Scope scope);

struct PrecedenceModel {
  std::string source;
  std::shared_ptr<BlockingTable> table;  // the relations in both scopes
  std::vector<std::string> fixed;
  std::vector<std::string> fasteners;
  std::vector<std::string> targets;               // default targets (a problem's own override them)
  std::vector<std::string> tools;                 // per part, empty when not given
  std::vector<std::array<double, 3>> points;      // per part, metres
};

bool is_precedence_file(const std::string& path);
PrecedenceModel load_precedence(const std::string& path);

// Writes the table's AND/OR precedence (one direction per cell used, named d1, d2, ... in cell
// order) with the given fixed parts, tools and points. Deterministic text: writing what was read
// gives the same file.
void save_precedence(const std::string& path, const BlockingTable& table, Scope scope, const std::vector<std::string>& fixed,
                     const std::vector<std::string>& tools, const std::vector<std::array<double, 3>>& points);

}  // namespace apart
