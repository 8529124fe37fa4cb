# An output folder that cannot be created (under /proc).
name: unwritable
output: /proc/apart-cannot-write-here
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solvers:
  - {solver: greedy}
