# The MG17 10:1 planetary gearbox (MG17-G10.step, MIT, see README.md) for apart inspect and plan.
step: MG17-G10.step
deflection: 0.03       # coarser tessellations make the housing's curved faces cut each other
codepage: gb           # the circlip's name "Φ10Circlip" is written in GB2312, not in STEP's escapes
joints: inferred       # the eight M3 screws and the circlip, from the B-rep's cylinders
repair: [all]          # ten collapsed triangles of the housing
parts:
  MG17 output-1: {fixed: true}   # the gearbox body: housing and output shaft are one solid
annotations:
  # The simplified housing is solid where the flange's spigot, the bearing and the input shaft
  # sit, and the flange where the bearing's and the shaft's seats are: these overlaps are the
  # seats, each left along the input side (-z).
  - {fit: [42GN Input flange-1, MG17 output-1], axis: [0, 0, -1]}
  - {fit: [6801-1, MG17 output-1], axis: [0, 0, -1]}
  - {fit: [Input shaft-1, MG17 output-1], axis: [0, 0, -1]}
  - {fit: [6801-1, 42GN Input flange-1], axis: [0, 0, -1]}
  - {fit: [Input shaft-1, 42GN Input flange-1], axis: [0, 0, -1]}
