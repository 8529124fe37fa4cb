# Giri 2019, Fig. 8: a strap-type connecting-rod end (8 parts), built so that part 5's
# interference matrix along the six axis directions is the paper's Table 1 (the drawing is not in
# the text). The gib p5 runs through slots in the rod end p1 and the strap p2 with hooked heads, so
# each of them holds it in every direction; the brasses p3, p4 lie on its x- side, the cotter p6
# beside it (its head over the gib's end: y+), p7 and p8 on its x+ side, p8 against its head. By
# the paper's rule 4 the gib leaves by two moves, first x+ (the slots are wider than the gib) and
# then along y, once p6 and p8 are out. Our design; see papers/giri2019/README.md.
units: mm
parts:
  - name: p1  # rod end, slotted for the gib and cotter
    pieces:
      - box: [[-30, -5, -10], [0, 5, 20]]
      - box: [[8, -5, -10], [30, 5, 20]]
      - box: [[0, -5, -10], [8, 5, 0]]
      - box: [[0, -5, 10], [8, 5, 20]]
  - name: p2  # strap: two slotted cheeks and the bridge round the brasses
    pieces:
      - box: [[-40, 10, -10], [0, 15, 20]]
      - box: [[8, 10, -10], [30, 15, 20]]
      - box: [[0, 10, -10], [8, 15, 0]]
      - box: [[0, 10, 10], [8, 15, 20]]
      - box: [[-40, -15, -10], [0, -10, 20]]
      - box: [[8, -15, -10], [30, -10, 20]]
      - box: [[0, -15, -10], [8, -10, 0]]
      - box: [[0, -15, 10], [8, -10, 20]]
      - box: [[-45, -15, -10], [-40, 15, 20]]
  - name: p3  # brass, lower half
    pieces:
      - box: [[-40, -10, -10], [-30, 0, 20]]
  - name: p4  # brass, upper half
    pieces:
      - box: [[-40, 0, -10], [-30, 10, 20]]
  - name: p5  # gib: a bar through the slots with hooked heads
    pieces:
      - box: [[0, -20, 0], [4, 20, 10]]
      - box: [[-4, -24, 0], [4, -20, 10]]
      - box: [[-4, 20, 0], [4, 24, 10]]
  - name: p6  # cotter: beside the gib in the slots, its head over the gib's end
    pieces:
      - box: [[4, -18, 0], [8, 18, 10]]
      - box: [[0, 26, 0], [8, 30, 10]]
  - name: p7  # set screw block on the rod end
    pieces:
      - box: [[20, 5, 0], [25, 9, 10]]
  - name: p8  # locking piece against the gib's head
    pieces:
      - box: [[4, 20, 0], [8, 24, 10]]
