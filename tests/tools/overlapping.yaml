# Two boxes that interpenetrate: blocking must refuse them with a clear error.
units: mm
parts:
  - name: a
    box: [[0, 0, 0], [2, 2, 2]]
  - name: b
    box: [[1, 1, 1], [3, 3, 3]]
