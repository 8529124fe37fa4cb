// Two-step removals (Giri 2019, rules 1 and 4), exact: a part first moves along u by a finite
// distance, then leaves along v. Where a part is held along u only at a distance, rule 4 moves it
// up to that distance ("the positive obstruction value") and rule 1 by its own size along u (when
// that is shorter); each of the table's other directions v is then tried. A move is kept when no
// single translation of the table is free of a subset of its blockers, and appended to the table
// as a cell of its own (the representative v, `first_move` the displacement); for every other part
// that cell is blocked by all. The blockers of a move are the parts whose interior the part meets
// anywhere along the path (segment, then ray), decided exactly on convex pieces; the distance is
// fixed in the full assembly, so removing parts never invalidates a move. As in the paper, rule 1
// applies to visible parts only (seen in some axis view, geometry/visibility.h); rule 4's move, up
// to the obstruction, is tried for every part.
#pragma once

#include "blocking/blocking_table.h"
#include "model/assembly.h"

#include <cstddef>

namespace apart {

struct TwoStepStats {
  size_t candidates = 0, added = 0;
};

// The parts whose interior `part` meets when it moves by `first`, then along `then` to infinity
// (exact, on convex pieces).
PartSet two_step_blockers(const Assembly& assembly, size_t part, const Vec3& first, const Vec3& then);

// The table with the two-step moves of `assembly` appended; the table must have a finite
// direction set. 3D only.
BlockingTable with_two_step_moves(const BlockingTable& table, const Assembly& assembly, TwoStepStats* stats = nullptr);

}  // namespace apart
