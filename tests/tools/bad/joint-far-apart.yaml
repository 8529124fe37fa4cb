# A threaded annotation naming the wrong part: the lid lies 24 mm from the screw (whose size is
# 3 mm), so no thread can join them (cli.bad.joint_far_apart).
units: mm
parts:
  - {name: plate, box: [[0, 0, 0], [10, 10, 1]], fixed: true}
  - {name: screw, box: [[4, 4, 1], [6, 6, 4]]}
  - {name: lid, box: [[30, 0, 0], [40, 10, 1]]}
annotations:
  - threaded: [screw, lid]
