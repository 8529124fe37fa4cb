# Every solver on every shipped dataset and on generated ones (mwp and pie plan by their wave
# rules, ga by its edge cuts: where they find no plan the table says so): cost, gap to the exact optimum,
# proven-optimal rate, time and nodes. `apart table out/shootout/runs.jsonl --metric gap` etc.
# Budget 10 s per run: plain bnb does not finish the larger random problems in it.
name: shootout
output: out
budget: {seconds: 10}
seeds: [1]
datasets:
  - {name: box-stack, file: datasets/box-stack/assembly.yaml}
  - {name: peg-blind-hole, file: datasets/peg-blind-hole/assembly.yaml}
  - {name: peg-through-hole, file: datasets/peg-through-hole/assembly.yaml}
  - {name: screw-two-plates, file: datasets/screw-two-plates/assembly.yaml}
  - {name: l-in-slot, file: datasets/l-in-slot/assembly.yaml}
  - {name: interlocked-three, file: datasets/interlocked-three/assembly.yaml}
  - {name: 2d-peg-in-slot, file: datasets/2d-peg-in-slot/assembly.yaml}
  - {name: 2d-interlocked, file: datasets/2d-interlocked/assembly.yaml}
  - {name: cube-grid-2, generate: {family: cube_grid, k: 2}, directions: axes}
  - {name: plate-stack-3, generate: {family: plate_stack, n: 3}, directions: cube}
  - {name: log-cabin-9, generate: {family: log_cabin, n: 9}, directions: cube}
  - {name: random-10-s1, generate: {family: random_precedence, parts: 10, seed: 1}}
  - {name: random-10-s2, generate: {family: random_precedence, parts: 10, seed: 2}}
  - {name: random-10-s3, generate: {family: random_precedence, parts: 10, seed: 3}}
  - {name: random-14-s1, generate: {family: random_precedence, parts: 14, seed: 1}}
  - {name: random-14-s2, generate: {family: random_precedence, parts: 14, seed: 2}}
  - {name: random-14-s3, generate: {family: random_precedence, parts: 14, seed: 3}}
  - {name: random-18-s1, generate: {family: random_precedence, parts: 18, seed: 1}}
  - {name: random-18-s2, generate: {family: random_precedence, parts: 18, seed: 2}}
  - {name: random-18-s3, generate: {family: random_precedence, parts: 18, seed: 3}}
  # Larger: 27 cubes and 24 sticks (many equal plans), 40 parts with four tools (engine class), 100 and 300 parts,
  # and 11 plates of 8 identical bolts (100 parts) with the middle plate to reach (interchangeable bolts).
  - {name: cube-grid-3, generate: {family: cube_grid, k: 3}, directions: axes}
  - {name: woodpile-24, generate: {family: woodpile, n: 24, length: 6}, directions: axes}
  - {name: random-40-4tools, generate: {family: random_precedence, parts: 40, tools: 4, seed: 1}}
  - {name: random-100, generate: {family: random_precedence, parts: 100, density: 0.05, seed: 1}}
  - {name: random-300, generate: {family: random_precedence, parts: 300, density: 0.01, seed: 1}}
  - {name: bolted-plates-100, generate: {family: bolted_plates, plates: 11, bolts: 8}, directions: cube, objective: removals, targets: [plate5]}
solvers:
  - {solver: exact}
  - {name: exact (no symmetry), solver: exact, params: {symmetry: false}}
  - {name: bnb, solver: bnb}
  - {name: bnb+bounds, solver: bnb, params: {tool_bound: true, travel_bound: true, dominance: true}}
  - {solver: greedy}
  - {solver: beam, params: {width: [4, 32]}}
  - {solver: mwp}
  - {solver: pie}
  - {solver: ga}
