# A small grid for the CLI tests: two datasets x three solvers.
name: small
output: OUTDIR
datasets:
  - {name: stack, file: DATA/box-stack/assembly.yaml}
  - {name: screw, file: DATA/screw-two-plates/assembly.yaml, directions: cube, objective: removals, targets: [top_plate]}
solvers:
  - {solver: exact}
  - {name: bnb-bounds, solver: bnb, params: {tool_bound: true, travel_bound: true, count_bound: true}}
  - {solver: greedy}
