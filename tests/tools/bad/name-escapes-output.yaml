# Issue 34: an experiment name is the store's folder, never a path: this one wrote three levels up.
name: ../../../escaped-run
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solvers:
  - {solver: greedy}
