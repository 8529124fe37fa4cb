# MWP and PIE against the exact minimum number of removals (issue: Srinivasan & Gadh 2000,
# validation): random precedence problems of 8 and 16 parts with 3 and 5 random targets, 125 of
# each of three sizes and two kinds (750 problems): one-dependent (the paper's assumption 3: each direction of a part is held by one part or
# closed) and general (any number of blockers per direction, so a part may need two removed at
# once, which the waves cannot express). Tables: `apart table out/srinivasan2000-validation/runs.jsonl
# --rows group --metric optimal` (and gap --aggregate max, found, events, seconds).
name: srinivasan2000-validation
description: MWP and PIE against the exact minimum on random problems
output: out
budget: {seconds: 20}
seeds: [1]
datasets:
  - {name: one-dependent 8/3, objective: removals,
     generate: {family: random_precedence, parts: 8, one_dependent: true, density: 0.3, targets: 3, seed: 1..125}}
  - {name: one-dependent 16/3, objective: removals,
     generate: {family: random_precedence, parts: 16, one_dependent: true, density: 0.3, targets: 3, seed: 1..125}}
  - {name: one-dependent 16/5, objective: removals,
     generate: {family: random_precedence, parts: 16, one_dependent: true, density: 0.3, targets: 5, seed: 1..125}}
  - {name: general 8/3, objective: removals,
     generate: {family: random_precedence, parts: 8, density: 0.2, targets: 3, seed: 1..125}}
  - {name: general 16/3, objective: removals,
     generate: {family: random_precedence, parts: 16, density: 0.2, targets: 3, seed: 1..125}}
  - {name: general 16/5, objective: removals,
     generate: {family: random_precedence, parts: 16, density: 0.2, targets: 5, seed: 1..125}}
solvers:
  - {solver: exact}
  - {solver: mwp}
  - {solver: pie}
