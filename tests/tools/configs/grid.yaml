# Generated datasets and a parameter grid, for the shard/merge and table tests.
name: grid
output: OUTDIR
datasets:
  - {name: precedence-12, generate: {family: random_precedence, parts: 12, seed: 1}}
  - {name: cubes-2, generate: {family: cube_grid, k: 2}, directions: axes}
solvers:
  - {solver: exact}
  - {solver: greedy}
  - {solver: beam, params: {width: [1, 4]}}
