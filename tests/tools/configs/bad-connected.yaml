# Connected states asked of a dataset, and a solver that plans by its own wave rules.
name: bad
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml, connected: true}
solvers:
  - {solver: exact}
  - {solver: mwp}
