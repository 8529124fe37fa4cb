# A generator grid: a range and a list expand into one dataset per combination, grouped by name.
name: gengrid
output: OUTDIR
datasets:
  - {name: random, objective: removals,
     generate: {family: random_precedence, parts: 6, one_dependent: true, targets: 2, seed: 1..3, density: [0.2, 0.4]}}
solvers:
  - {solver: exact}
  - {solver: pie}
