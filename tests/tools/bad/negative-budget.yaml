# A negative time budget: refused with the line, not taken as "none".
name: negative-budget
budget: {seconds: -1}
datasets:
  - {name: stack, file: datasets/box-stack/assembly.yaml}
solvers:
  - {solver: greedy}
