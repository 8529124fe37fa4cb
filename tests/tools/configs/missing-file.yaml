# The dataset file does not exist.
name: bad
datasets:
  - {name: nothing, file: no/such.yaml}
solvers:
  - {solver: exact}
