# The GA against the exact optimum (issue: Giri 2019, item 5): 30 seeds per problem, single-part
# steps (so `exact` is the optimum over every plan the GA can return), objective costa (travel
# between part centroids; these datasets have no tools, the random ones have three). Tables:
# `apart table out/giri2019-ga-vs-exact/runs.jsonl --metric found|optimal|gap|seconds`.
# "ga (paper)" decodes as Giri 2019 does; "ga" waits with cuts that cannot be made yet (repair,
# ours); random 20 and 30 are beyond what the paper's decoding finds plans for.
name: giri2019-ga-vs-exact
description: the Giri 2019 GA against the exact optimum over 30 seeds
output: out
budget: {seconds: 30}
seeds: 1..30
datasets:
  - {name: cylinder, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true}
  - {name: connecting rod, file: datasets/giri2019-connecting-rod/assembly.yaml, directions: axes, two_step: true}
  - {name: machine screw, file: datasets/giri2019-machine-screw/assembly.yaml, directions: axes, two_step: true}
  - {name: screwed joint, file: datasets/giri2019-screwed-joint/assembly.yaml, directions: axes, two_step: true}
  - {name: random 8, generate: {family: random_precedence, parts: 8, density: 0.15, seed: [1, 2, 3]}}
  - {name: random 12, generate: {family: random_precedence, parts: 12, density: 0.15, seed: [1, 2, 3]}}
  - {name: random 20, generate: {family: random_precedence, parts: 20, density: 0.15, seed: [1, 2, 3]}}
  - {name: random 30, generate: {family: random_precedence, parts: 30, density: 0.15, seed: [1, 2, 3]}}
solvers:
  - {solver: exact}
  - {name: ga (paper), solver: ga, params: {repair: 0}}
  - {name: ga (paper) 300 generations, solver: ga, params: {repair: 0, generations: 300}}
  - {solver: ga}
