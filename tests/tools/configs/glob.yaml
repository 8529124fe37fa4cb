# Every shipped 2D assembly by a glob: datasets named "2d/<folder>".
name: glob
output: OUTDIR
datasets:
  - {name: 2d, files: "DATA/2d-*/assembly.yaml", objective: removals}
solvers:
  - {solver: exact}
