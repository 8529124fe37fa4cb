# Issue 34: a parameter grid that multiplies out to 10^10 datasets grew to 7.3 GB before a word;
# its size is computed first and refused.
name: too-large
datasets:
  - {name: cells, generate: {family: random_cells, cells: "1..40", parts: "1..40", seed: "1..99999"}}
solvers:
  - {solver: greedy}
