name: badrange
datasets:
  - {name: random,
     generate: {family: random_precedence, parts: 6, seed: 3..1}}
solvers:
  - {solver: exact}
