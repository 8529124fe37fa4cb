# Srinivasan & Gadh 2000 (seed 002): the paper's five examples (datasets/srinivasan2000, precedence
# files reconstructed from the text; see their descriptions and README.md here), each with the
# targets the paper uses, solved by MWP, PIE and the exact minimum number of removals. The paper's
# figures: n_S of the sequences (sections 1.1, 2.4, 3 and 4) and Fig. 14's event counts.
name: srinivasan2000
description: Srinivasan & Gadh 2000 wave propagation, the paper's examples
output: out
budget: {seconds: 60}
seeds: [1]
datasets:
  - name: fig1 C3
    file: datasets/srinivasan2000/fig01-test-assembly.yaml
    objective: removals
    targets: [C3]
    paper:
      - {figure: "n_S for {C3} (sec. 1.1)", value: "2", solver: pie, metric: steps}
  - name: fig1 C5
    file: datasets/srinivasan2000/fig01-test-assembly.yaml
    objective: removals
    targets: [C5]
    paper:
      - {figure: "n_S for {C5} (sec. 1.1)", value: "3", solver: pie, metric: steps}
  - name: fig1 C3 C5
    file: datasets/srinivasan2000/fig01-test-assembly.yaml
    objective: removals
    targets: [C3, C5]
    paper:
      - {figure: "OS n_S (sec. 1.1, Fig. 7)", value: "4", solver: mwp, metric: steps}
      - {figure: "OS n_S (Fig. 9)", value: "4", solver: pie, metric: steps}
      - {figure: "Fig. 14 MWP events", value: "4", solver: mwp, metric: events}
      - {figure: "Fig. 14 PIE events", value: "4", solver: pie, metric: events}
      - {figure: "Fig. 7 time steps with propagation", value: "2", solver: mwp, metric: time_steps}
  - name: fig1 complete
    file: datasets/srinivasan2000/fig01-test-assembly.yaml
    objective: removals
    paper:
      - {figure: "CD n_S (sec. 1)", value: "9", solver: exact, metric: steps}
  - name: fig3 vice C4 C5
    file: datasets/srinivasan2000/fig03-machine-vice.yaml
    objective: removals
    targets: [C4, C5]
    paper:
      - {figure: "n_S (Fig. 6)", value: "4", solver: mwp, metric: steps}
      - {figure: "Fig. 14 MWP events", value: "4", solver: mwp, metric: events}
      - {figure: "Fig. 14 PIE events", value: "4", solver: pie, metric: events}
  - name: fig8 wheel support C5 C6 C7
    file: datasets/srinivasan2000/fig08-wheel-support.yaml
    objective: removals
    targets: [C5, C6, C7]
    paper:
      - {figure: "Fig. 14 MWP events", value: "13", solver: mwp, metric: events}
      - {figure: "Fig. 14 PIE events", value: "7", solver: pie, metric: events}
      - {figure: "Fig. 11 phi-2 events", value: "4", solver: pie, metric: phi2}
  - name: fig10 toy C3 C4
    file: datasets/srinivasan2000/fig10-toy.yaml
    objective: removals
    targets: [C3, C4]
    paper:
      - {figure: "n_S (sec. 4)", value: "4", solver: pie, metric: steps}
      - {figure: "Fig. 14 MWP events", value: "8", solver: mwp, metric: events}
      - {figure: "Fig. 14 PIE events", value: "6", solver: pie, metric: events}
  - name: fig12 gear reducer
    file: datasets/srinivasan2000/fig12-gear-reducer.yaml
    objective: removals
    targets: [C2, C3, C4, C12, C13, C16, C20, C22]
    paper:
      - {figure: "OS n_S without fasteners (sec. 4)", value: "13", solver: pie, metric: n_s}
      - {figure: "OS n_S with J1-J4 (sec. 4)", value: "17", solver: pie, metric: steps}
      - {figure: "Fig. 14 MWP events", value: "293", solver: mwp, metric: events}
      - {figure: "Fig. 14 PIE events", value: "49", solver: pie, metric: events}
solvers:
  - {solver: exact}
  - {solver: mwp}
  - {solver: pie}
