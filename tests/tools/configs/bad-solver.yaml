# No solver is called 'tabu'.
name: bad
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solvers:
  - {solver: tabu}
