// Generated assembly families whose size can be scaled, for benchmarks and experiments. Every
// part is made of axis-aligned boxes given as convex pieces, all contacts exact, except the
// stick maze's pegs and the tessellated cylinders.
#pragma once

#include "model/assembly.h"

namespace apart::datasets {

// A k x k x k grid of touching unit cubes (k^3 parts).
Assembly cube_grid(int k);

// n plates on a fixed base held by n bolts: every bolt passes through every plate into the base,
// its head on the top plate (2n + 1 parts).
Assembly plate_stack(int n);

// A fixed base with `plates` plates in a row on it, each held down by `bolts` identical bolts in
// two rows (a 2 x 2 shank through the plate into a blind hole in the base, a 4 x 4 head on the
// plate; tool "hex key", plates "gripper"): plates * (bolts + 1) + 1 parts, many interchangeable.
// A bolt leaves only upward; a plate upward once its own bolts are out.
Assembly bolted_plates(int plates, int bolts);

// A woodpile of n sticks: layers of three parallel sticks, alternating along x and y, each stick
// a row of `length` unit boxes (n * length convex pieces in all).
Assembly woodpile(int n, int length = 6);

// An interlocking log cabin of n sticks (a stick puzzle): layers of three parallel sticks at
// 1, 3, 5 across, alternating along x and y, layer l at heights l/2 .. l/2 + 1, so that
// consecutive layers overlap by half a stick where they cross; there the lower stick is notched
// (cut down to half height) and the upper one sits in the notch. Each stick is a row of `length`
// unit cells (length >= 7, so that the crossing sticks stick out on both sides). Inner layers
// are locked in every direction; the outer layers slide out along their notches (the test
// derives which directions).
Assembly log_cabin(int n, int length = 7);

// A stick maze of 18 sticks (the class of interlocking puzzles Fogel & Halperin's SGAL benchmarks):
// six along each axis in a touching lattice (x sticks at even y and odd z, y sticks at even z and
// odd x, z sticks at even x and odd y, each 7 cells long, cells 3000 units), held by tight pegs,
// regular `peg_sides`-gons (3..32) of circumradius 1000 rounded to integers, 1000 long, in blind
// holes of the stick they touch (the holed cell as convex sectors around the hole).
// The pegs are placed so that, for each axis, the pegs across it join all sticks but the loose
// one, x_y2_z1; interlocked, the loose stick has one peg, up into the y stick above it, and no
// subassembly can move in any direction; separable, that peg and its hole are left out and the
// loose stick slides out along x (the tests argue both).
// `loose_decimal`: SGAL's kind of peg (issue 33): holes regular n-gons of circumradius 1000,
// pegs regular n-gons of circumradius 950 and 950 long, corners as 14-digit decimals, so that
// the pegs touch nothing and the pieces' planes are in general position. The verdicts are the
// same (a peg in a blind hole still blocks every direction but out along its axis globally).
enum class PegFit { tight_integer, loose_decimal };
Assembly stick_maze(int peg_sides, bool interlocked, PegFit fit = PegFit::tight_integer);
// The index of the loose stick, x_y2_z1.
size_t stick_maze_loose_stick();

// n tessellated cylinders as a CAD export gives them (issue 36's eight cylinders): regular
// `sides`-gon prisms of radius 5 and corners rounded to six decimals, each a triangle mesh
// (4 sides - 4 triangles), not declared convex. `row`: standing 12 apart along x (2 between
// neighbours), 20 high, touching nothing; `stack`: coaxial, 10 high each, each on the one below.
enum class CylinderLayout { row, stack };
Assembly cylinders(int n, int sides, CylinderLayout layout);

}  // namespace apart::datasets
