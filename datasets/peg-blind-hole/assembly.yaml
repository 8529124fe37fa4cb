# A square peg in a blind square hole: the block is given as five convex pieces (a floor and four
# walls around the pocket); the peg touches the floor and all four walls and sticks out on top.
units: mm
parts:
  - name: block
    fixed: true
    pieces:
      - box: [[0, 0, 0], [30, 30, 10]]     # floor under the pocket
      - box: [[0, 0, 10], [10, 30, 30]]    # wall x-
      - box: [[20, 0, 10], [30, 30, 30]]   # wall x+
      - box: [[10, 0, 10], [20, 10, 30]]   # wall y-
      - box: [[10, 20, 10], [20, 30, 30]]  # wall y+
  - name: peg
    box: [[10, 10, 10], [20, 20, 40]]
    tool: gripper
