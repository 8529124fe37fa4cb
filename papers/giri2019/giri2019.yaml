# Giri 2019 (seed 001) on our reconstructions of its examples (datasets/giri2019-*; the drawings
# are not in the text, see README.md here): blocking along the six axis directions (the paper's
# interference matrix columns), two-step moves on (rules 1 and 4). The paper's figures: the contact
# graph's 12 edges, TC1 (n a1 = 240) reached by the GA, six operations for complete disassembly
# (subassembly splits allowed, as in Table 2: the GA's fewest operations of a feasible sequence),
# and the fewest removals that free single parts ("Results and discussions"; single-part steps,
# since a part inside a subassembly that left is not yet apart).
name: giri2019
description: Giri 2019 genetic algorithm, the paper's examples
output: out
budget: {seconds: 60}
seeds: [1]
datasets:
  - name: cylinder
    file: datasets/giri2019-cylinder/assembly.yaml
    directions: axes
    two_step: true
    subassemblies: true
    objective: removals
    paper:
      - {figure: contact graph edges (n), value: "12", solver: ga, metric: edges}
      - {figure: "TC1 = n a1", value: "240", solver: ga, metric: tc1}
      - {figure: best fitness (no illegal cut), value: "240", solver: ga, metric: best_fitness}
      - {figure: operations for complete disassembly, value: "6", solver: ga, metric: fewest_operations}
  - {name: cylinder p2 first, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p2],
     paper: [{figure: "part 2 can be removed first", value: "1", solver: exact, metric: steps}]}
  - {name: cylinder p7 first, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p7],
     paper: [{figure: "part 7 can be removed first", value: "1", solver: exact, metric: steps}]}
  - {name: cylinder p1, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p1],
     paper: [{figure: "part 1 needs two operations", value: "2", solver: exact, metric: steps}]}
  - {name: cylinder p4, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p4],
     paper: [{figure: "part 4 needs two operations", value: "2", solver: exact, metric: steps}]}
  - {name: cylinder p6, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p6],
     paper: [{figure: "part 6 needs two operations", value: "2", solver: exact, metric: steps}]}
  - {name: cylinder p5, file: datasets/giri2019-cylinder/assembly.yaml, directions: axes, two_step: true,
     objective: removals, targets: [p5],
     paper: [{figure: "part 5 needs three operations", value: "3", solver: exact, metric: steps}]}
  - {name: connecting rod, file: datasets/giri2019-connecting-rod/assembly.yaml, directions: axes, two_step: true,
     subassemblies: true, objective: removals}
  - {name: machine screw, file: datasets/giri2019-machine-screw/assembly.yaml, directions: axes, two_step: true,
     objective: removals}
  - {name: screwed joint, file: datasets/giri2019-screwed-joint/assembly.yaml, directions: axes, two_step: true,
     subassemblies: true, objective: removals}
solvers:
  - {solver: exact}
  - {solver: ga, params: {repair: 0}}  # the paper's decoding
