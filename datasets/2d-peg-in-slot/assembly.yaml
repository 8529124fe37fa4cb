# 2D: a rectangular peg in a U-shaped slot; it can leave upwards only.
units: mm
dimension: 2
parts:
  - name: slot
    fixed: true
    pieces:
      - rectangle: [[0, 0], [30, 10]]
      - rectangle: [[0, 10], [10, 30]]
      - rectangle: [[20, 10], [30, 30]]
  - name: peg
    rectangle: [[10, 10], [20, 40]]
    tool: gripper
