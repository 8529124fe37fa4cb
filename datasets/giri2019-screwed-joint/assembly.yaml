# Giri 2019, Figs. 3 and 4: a screwed joint, built from the paper's description (the drawing is not
# in the text): a bracket (the top part) screwed to the base reaches over the middle part, a collar
# on the base's peg that can move along z+ only; the bracket's arm is further above the collar than
# the collar is tall, so the collar leaves in two moves (rule 1) while the bracket is there, or in
# one once the screw and the bracket are out. Square sections for exact contacts. Ours.
units: mm
parts:
  - name: base
    fixed: true
    pieces:
      - box: [[-30, -15, 0], [19, 15, 10]]  # plate, with a hole for the screw at x 19..23
      - box: [[23, -15, 0], [30, 15, 10]]
      - box: [[19, -15, 0], [23, -2, 10]]
      - box: [[19, 2, 0], [23, 15, 10]]
      - box: [[-4, -4, 10], [4, 4, 22]]     # peg
  - name: middle
    pieces:                                 # collar round the peg
      - box: [[-10, -10, 10], [-4, 10, 18]]
      - box: [[4, -10, 10], [10, 10, 18]]
      - box: [[-4, -10, 10], [4, -4, 18]]
      - box: [[-4, 4, 10], [4, 10, 18]]
  - name: top
    pieces:                                 # bracket: foot, post, arm over the collar
      - box: [[16, -6, 10], [19, 6, 14]]    # foot, with a hole for the screw
      - box: [[23, -6, 10], [28, 6, 14]]
      - box: [[19, -6, 10], [23, -2, 14]]
      - box: [[19, 2, 10], [23, 6, 14]]
      - box: [[24, -6, 14], [28, 6, 40]]
      - box: [[-12, -6, 36], [24, 6, 40]]
  - name: screw
    fastener: screw
    pieces:
      - box: [[19, -2, 0], [23, 2, 14]]     # shank through the foot into the plate
      - box: [[18, -3, 14], [24, 3, 17]]    # head on the foot
annotations:
  - threaded: [screw, base]
