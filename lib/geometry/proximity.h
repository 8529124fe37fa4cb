// Which parts lie within a stated gap of each other, exactly: the distance between two solids is
// the least distance between their boundary triangles (0 where they touch), compared squared
// with the gap squared in rationals. Connected states (planning/problem.h) count such parts as in
// contact where a clearance, or a model drawn with a gap, leaves the touching ones apart.
// Beyond the seeds: none of them has proximity contacts.
#pragma once

#include "core/rational.h"
#include "model/assembly.h"

#include <utility>
#include <vector>

namespace apart {

// Pairs (i < j, in that order) of parts of a 3D assembly whose placed solids come within `gap`
// (>= 0) of each other. Part pairs run on every core.
std::vector<std::pair<size_t, size_t>> parts_within(const Assembly& assembly, const Rational& gap);
// The same for one pair of parts.
bool parts_within(const Assembly& assembly, size_t first, size_t second, const Rational& gap);

}  // namespace apart
