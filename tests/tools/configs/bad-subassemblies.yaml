# Subassembly steps allowed on a dataset, and a solver that removes one part at a time by its wave rules.
name: bad
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml, subassemblies: true}
solvers:
  - {solver: exact}
  - {solver: pie}
