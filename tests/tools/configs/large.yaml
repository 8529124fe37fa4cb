# Past one machine word of parts: 300 random parts (and a 300-part selective problem) through
# every solver, the store and the tables. Budgets keep the searches short: they stop with a bound.
name: large
output: OUTDIR
budget: {nodes: 3000, seconds: 20}
datasets:
  - {name: random-300, generate: {family: random_precedence, parts: 300, density: 0.01, seed: 1}}
  - {name: random-300-targets, objective: removals,
     generate: {family: random_precedence, parts: 300, density: 0.01, one_dependent: true, targets: 3, seed: 1}}
solvers:
  - {solver: greedy}
  - {solver: beam, params: {width: 2}}
  - {solver: bnb}
  - {solver: exact}
  - {solver: ga, params: {generations: 2, population: 4}}
  - {solver: mwp}
  - {solver: pie}
