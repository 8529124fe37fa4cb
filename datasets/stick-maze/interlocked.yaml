# The 18-stick maze with square pegs, interlocked (lib/datasets/families.h, stick_maze): generated,
# not stored (229 convex pieces). `apart ndbg datasets/stick-maze/interlocked.yaml` finds no cell in
# which any subassembly can move; peg_sides 3..32 gives n-gon pegs.
generate: {family: stick_maze, peg_sides: 4, interlocked: true}
