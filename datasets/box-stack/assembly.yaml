# Three boxes stacked on a fixed base plate, each face-touching the one below.
units: mm
parts:
  - name: base
    box: [[0, 0, 0], [40, 40, 5]]
    fixed: true
  - name: bottom
    box: [[5, 5, 5], [35, 35, 15]]
    tool: gripper
  - name: middle
    box: [[10, 10, 15], [30, 30, 25]]
    tool: gripper
  - name: top
    box: [[15, 15, 25], [25, 25, 30]]
    tool: suction
