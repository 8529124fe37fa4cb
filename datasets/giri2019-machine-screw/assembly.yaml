# Giri 2019, Fig. 5: a machine screw joint, built from the paper's description (the drawing is not
# in the text): the screw sits in a hole of the flange, which lets it move along z+ only (the
# paper's "concentric mating contact"); the handle's arm passes over it at a height greater than
# the screw's length. No single translation takes the screw out (z+ hits the arm); two moves do
# (rule 1): up by its own length, then sideways. Square sections for exact contacts. Ours.
units: mm
parts:
  - name: flange
    fixed: true
    pieces:
      - box: [[-20, -20, 0], [-3, 20, 10]]
      - box: [[3, -20, 0], [20, 20, 10]]
      - box: [[-3, -20, 0], [3, -3, 10]]
      - box: [[-3, 3, 0], [3, 20, 10]]
  - name: machine_screw
    fastener: screw
    pieces:
      - box: [[-3, -3, 0], [3, 3, 10]]    # shank, in the hole
      - box: [[-6, -6, 10], [6, 6, 14]]   # head
  - name: handle
    fixed: true
    pieces:
      - box: [[20, -5, 0], [26, 5, 40]]   # post on the flange's side
      - box: [[-10, -5, 34], [20, 5, 40]] # arm over the screw
