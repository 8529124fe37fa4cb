# Costa et al. 2018 (seed 000), section V, on the shipped starter motor: the paper's two
# configurations, with geometry alone (as in the paper: no thread modelled) and with the screws
# and bolts annotated as threaded into the part they hold. Blocking from the exact mesh engine on
# the STEP's candidate directions (cylinder and cone axes, shared plane normals), the analogue of
# the paper's mate directions. Tools from the upstream PartsTools file; DriveGearCasing is the
# fixed nose cone; penalty 0.5 per tool change; start at (0, 0, 0) with the universal gripper;
# distances in metres between part centroids.
#
# Tessellation 0.1 mm: at the default 0.5 mm the chords of the Housing's spigot cut into the
# DriveGearCasing's bore by more than the 0.2 mm clearance and the Housing can never leave.
name: costa2018
description: Costa 2018 starter-motor reproduction
output: out
budget: {seconds: 120}
seeds: [1]
datasets:
  - name: config1
    file: datasets/costa2018-starter-motor/StarterMotor.step
    deflection: 0.1
    repair: [all]
    clearance: 0.2
    exclude: [Shaft-1, Pinon-1, RubberStopper-1]
    directions: cad
    fixed: [DriveGearCasing-1]
    tools: datasets/costa2018-starter-motor/tools.txt
    objective: costa
    penalty: 0.5
    start: [0, 0, 0]
    start_tool: Universal gripper
    reference: centroid
    # Section V, Figures 3 and 4 (the first solution took 3 min 2 s, the optimum 30 h 24 min).
    paper:
      - {figure: first solution cost, value: "3.162", solver: bnb-first, metric: cost}
      - {figure: first solution travel (m), value: "0.662", solver: bnb-first, metric: travel_m}
      - {figure: first solution tool changes, value: "5", solver: bnb-first, metric: tool_changes}
      - {figure: first solution nodes, value: "12", solver: bnb-first, metric: nodes_expanded}
      - {figure: optimum cost, value: "2.560", solver: exact, metric: cost}
      - {figure: optimum travel (m), value: "0.560", solver: exact, metric: travel_m}
      - {figure: optimum tool changes, value: "4", solver: exact, metric: tool_changes}
      - {figure: bnb tree expansions, value: "16339", solver: bnb, metric: nodes_expanded}
      - {figure: bnb pruned branches, value: "9060", solver: bnb, metric: branches_pruned}
  - name: config2
    file: datasets/costa2018-starter-motor/StarterMotor.step
    deflection: 0.1
    repair: [all]
    clearance: 0.2
    exclude: [Shaft-1, Pinon-1, RubberStopper-1, BraidedCable-1, Solenoid-1, MountingScrew-1, MountingScrew-2, MountingScrew-3]
    directions: cad
    fixed: [DriveGearCasing-1]
    tools: datasets/costa2018-starter-motor/tools.txt
    objective: costa
    penalty: 0.5
    # Section V, Figures 5 and 6 (1 min to the first solution, 11 min 27 s to the optimum).
    paper:
      - {figure: first solution cost, value: "2.290", solver: bnb-first, metric: cost}
      - {figure: first solution travel (m), value: "0.290", solver: bnb-first, metric: travel_m}
      - {figure: first solution nodes, value: "7", solver: bnb-first, metric: nodes_expanded}
      - {figure: optimum cost, value: "1.771", solver: exact, metric: cost}
      - {figure: optimum travel (m), value: "0.271", solver: exact, metric: travel_m}
      - {figure: bnb tree expansions, value: "122", solver: bnb, metric: nodes_expanded}
      - {figure: bnb pruned branches, value: "37", solver: bnb, metric: branches_pruned}
  - name: config1-threaded
    file: datasets/costa2018-starter-motor/StarterMotor.step
    deflection: 0.1
    repair: [all]
    clearance: 0.2
    exclude: [Shaft-1, Pinon-1, RubberStopper-1]
    directions: cad
    fixed: [DriveGearCasing-1]
    tools: datasets/costa2018-starter-motor/tools.txt
    # Which part each fastener screws into (our reading of the model, see the dataset README).
    threaded: [[Bolt-1, DriveGearCasing-1], [Bolt-2, DriveGearCasing-1], [Screw-1, CommutatorEndCover-1],
               [Screw-2, CommutatorEndCover-1], [MountingScrew-1, Solenoid-1], [MountingScrew-2, Solenoid-1],
               [MountingScrew-3, Solenoid-1]]
    objective: costa
    penalty: 0.5
  - name: config2-threaded
    file: datasets/costa2018-starter-motor/StarterMotor.step
    deflection: 0.1
    repair: [all]
    clearance: 0.2
    exclude: [Shaft-1, Pinon-1, RubberStopper-1, BraidedCable-1, Solenoid-1, MountingScrew-1, MountingScrew-2, MountingScrew-3]
    directions: cad
    fixed: [DriveGearCasing-1]
    tools: datasets/costa2018-starter-motor/tools.txt
    threaded: [[Bolt-1, DriveGearCasing-1], [Bolt-2, DriveGearCasing-1], [Screw-1, CommutatorEndCover-1],
               [Screw-2, CommutatorEndCover-1]]
    objective: costa
    penalty: 0.5
solvers:
  - {name: bnb-first, solver: bnb, params: {stop_at_first: true}}
  - {name: bnb, solver: bnb}
  - {name: bnb-no-cache, solver: bnb, params: {cache: false}}
  - {name: bnb+bounds+dominance, solver: bnb, params: {tool_bound: true, travel_bound: true, dominance: true}}
  - {name: exact, solver: exact}
  - {name: greedy, solver: greedy}
  - {name: beam-8, solver: beam, params: {width: 8}}
