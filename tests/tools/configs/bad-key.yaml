# 'solverz' is not a key of an experiment.
name: bad
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solverz:
  - {solver: exact}
