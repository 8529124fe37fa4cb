# peg_sides past 32: a 64-gon of radius 1000 is not strictly convex on integers.
generate: {family: stick_maze, peg_sides: 64}
