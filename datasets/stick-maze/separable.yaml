# The 18-stick maze with square pegs, separable: the interlocked one less the loose stick's peg
# (and its hole); the loose stick x_y2_z1 slides out along x and -x, and nowhere else.
generate: {family: stick_maze, peg_sides: 4, interlocked: false}
