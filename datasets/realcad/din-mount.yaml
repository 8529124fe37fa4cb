# The Voron SKR E3 V3 DIN-rail mount (SKR_E3_V3_Din_Mount.step, GPL-3.0, LICENSE-Voron-GPL-3.0.txt)
# with what its STEP file cannot say. Plan it:
#   build/tools/apart plan datasets/realcad/din-mount.yaml --cad-directions --solver bnb
step: SKR_E3_V3_Din_Mount.step
repair: [all]      # fins: the self-tapping screws' thread ends hang a doubled sliver on one edge
joints: inferred   # the B-rep's fits: the M3 screws tap the bracket, the M2 screws the DIN clip
clearance: 0.1     # the threads cut into plastic: interference 0.05 to 0.15 mm on the radius
parts:
  SKR_E3_Bracket-1: {fixed: true}   # the bracket carries the board and stays
