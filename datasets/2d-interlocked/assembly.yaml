# 2D: a T-shaped part caught in a channel with inward lips; no translation separates the two.
units: mm
dimension: 2
parts:
  - name: channel
    pieces:
      - rectangle: [[0, 0], [8, 2]]   # floor
      - rectangle: [[0, 2], [2, 8]]   # wall left
      - rectangle: [[6, 2], [8, 8]]   # wall right
      - rectangle: [[2, 6], [3, 8]]   # lip left
      - rectangle: [[5, 6], [6, 8]]   # lip right
  - name: anchor
    polygon: [[2, 2], [6, 2], [6, 6], [5, 6], [5, 10], [3, 10], [3, 6], [2, 6]]
