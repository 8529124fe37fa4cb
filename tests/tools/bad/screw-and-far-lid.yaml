# A screw on a plate and a lid 24 mm away, no annotations: --threaded screw,lid names the wrong part
# (cli.bad.threaded_flag_far_apart).
units: mm
parts:
  - {name: plate, box: [[0, 0, 0], [10, 10, 1]], fixed: true}
  - {name: screw, box: [[4, 4, 1], [6, 6, 4]]}
  - {name: lid, box: [[30, 0, 0], [40, 10, 1]]}
