// Random assemblies (property tests, benchmarks, experiments): a box cut by random planes into convex cells (a random
// binary space partition), cells grouped into parts (so parts may be non-convex, L- and U-like),
// the whole optionally turned by a rational rotation. Every pair of cells touches exactly where
// it meets (faces, edges or points) and nothing overlaps, by construction.
#pragma once

#include "model/assembly.h"

#include <random>

namespace apart::datasets {

struct RandomAssemblyOptions {
  int cells = 5;             // convex cells
  int parts = 4;             // parts (cells are dealt out to them)
  bool axis_aligned = false; // cut planes normal to the axes only (touching boxes)
  bool rotate = false;       // turn the whole assembly by a random rational rotation
};

Assembly random_assembly(std::mt19937& rng, const RandomAssemblyOptions& options);

// A random primitive integer direction with components in [-range, range].
Vec3 random_direction(std::mt19937& rng, int range = 5);

}  // namespace apart::datasets
