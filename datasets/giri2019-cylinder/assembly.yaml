# Giri 2019, Fig. 6: the double-acting cylinder (7 parts), built from the paper's description
# (its drawing is not in the text): the barrel p1 between a rear cap p2 and a front cap p5; the
# piston p4 inside the barrel, at the rear end of its stroke, screwed onto the rod p3; the rod
# runs through the piston, both caps, the gland p6 and the circlip p7, which sit in a recess of the
# front cap. Square sections stand in for the round ones so that every contact is exact; the
# contact graph has the paper's 12 edges. The screwed joint is an annotation: the piston must be
# unscrewed (it slides off the rod's end) before the rod can move. Axis: z (rear up). Our design,
# from the paper's text; see papers/giri2019/README.md.
units: mm
parts:
  - name: p1  # barrel
    pieces:
      - box: [[-30, -30, 20], [-20, 30, 100]]
      - box: [[20, -30, 20], [30, 30, 100]]
      - box: [[-20, -30, 20], [20, -20, 100]]
      - box: [[-20, 20, 20], [20, 30, 100]]
  - name: p2  # rear end cap (the rod passes through it)
    pieces:
      - box: [[-30, -30, 100], [-10, 30, 110]]
      - box: [[10, -30, 100], [30, 30, 110]]
      - box: [[-10, -30, 100], [10, -10, 110]]
      - box: [[-10, 10, 100], [10, 30, 110]]
  - name: p3  # piston rod
    pieces:
      - box: [[-10, -10, -30], [10, 10, 130]]
  - name: p4  # piston, screwed onto the rod
    pieces:
      - box: [[-20, -20, 90], [-10, 20, 100]]
      - box: [[10, -20, 90], [20, 20, 100]]
      - box: [[-10, -20, 90], [10, -10, 100]]
      - box: [[-10, 10, 90], [10, 20, 100]]
  - name: p5  # front end cap with a recess for the gland
    pieces:
      - box: [[-30, -30, 10], [-10, 30, 20]]
      - box: [[10, -30, 10], [30, 30, 20]]
      - box: [[-10, -30, 10], [10, -10, 20]]
      - box: [[-10, 10, 10], [10, 30, 20]]
      - box: [[-30, -30, 0], [-15, 30, 10]]
      - box: [[15, -30, 0], [30, 30, 10]]
      - box: [[-15, -30, 0], [15, -15, 10]]
      - box: [[-15, 15, 0], [15, 30, 10]]
  - name: p6  # gland
    pieces:
      - box: [[-15, -15, 4], [-10, 15, 10]]
      - box: [[10, -15, 4], [15, 15, 10]]
      - box: [[-10, -15, 4], [10, -10, 10]]
      - box: [[-10, 10, 4], [10, 15, 10]]
  - name: p7  # circlip holding the gland
    fastener: circlip
    pieces:
      - box: [[-15, -15, 0], [-10, 15, 4]]
      - box: [[10, -15, 0], [15, 15, 4]]
      - box: [[-10, -15, 0], [10, -10, 4]]
      - box: [[-10, 10, 0], [10, 15, 4]]
annotations:
  - threaded: [p4, p3]
