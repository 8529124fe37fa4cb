# Issue 34: an empty output folder made the store /NAME at the filesystem root.
name: ok
output: ""
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solvers:
  - {solver: greedy}
