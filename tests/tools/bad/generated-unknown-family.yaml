# A generated assembly file naming a family that does not exist.
generate: {family: stick_mace, peg_sides: 4}
