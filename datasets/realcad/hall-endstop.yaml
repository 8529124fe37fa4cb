# The Voron Hall-effect XY endstop board (Hall_Effect_XY_Endstop.step, GPL-3.0, see README.md).
step: Hall_Effect_XY_Endstop.step
parts:
  COMPOUND-1: {fixed: true}   # the board itself (KiCad names it so; its parent is the root)
# Components come off normal to the board, up from its top and down from its bottom (their
# solder is not modelled, so geometry alone would also let them slide across the board).
directions: [[0, 0, 1], [0, 0, -1]]
