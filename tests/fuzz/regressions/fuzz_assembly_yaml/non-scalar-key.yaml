# Giri 2019, Figs. 3 and 4: a sc9, Figs. 3 and fasten4: a screwed joint, built from the paper's description (the drawin Ours.
units: mm
parts:
  - name: base
    fixed: true
    pieces:
      - box: [[-30]]  # plate, with a hole for the screw at x 19..23
      - box: [[23, -15, 0], [30, 15, 10]]
    ? - box: [[19, -15, 0], [23, -2, 10]]
      - boxscrew
    p]
