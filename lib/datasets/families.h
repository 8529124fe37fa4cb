// Generated assembly families whose size can be scaled, for benchmarks and experiments. Every
// part is made of axis-aligned boxes given as convex pieces, all contacts exact.
#pragma once

#include "model/assembly.h"

namespace apart::datasets {

// A k x k x k grid of touching unit cubes (k^3 parts).
Assembly cube_grid(int k);

// n plates on a fixed base held by n bolts: every bolt passes through every plate into the base,
// its head on the top plate (2n + 1 parts).
Assembly plate_stack(int n);

// A woodpile of n sticks: layers of three parallel sticks, alternating along x and y, each stick
// a row of `length` unit boxes (n * length convex pieces in all).
Assembly woodpile(int n, int length = 6);

}  // namespace apart::datasets
