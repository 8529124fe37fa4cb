# Two-step moves asked of a 2D dataset: the error names the options as this config spells them.
name: bad
datasets:
  - {name: peg, file: datasets/2d-peg-in-slot/assembly.yaml, two_step: true}
solvers:
  - {solver: exact}
