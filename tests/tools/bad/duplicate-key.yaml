# The same key twice in one mapping: YAML forbids it (yaml-cpp would keep the first silently).
units: mm
parts:
  - name: base
    box: [[0, 0, 0], [4, 4, 1]]
    box: [[0, 0, 0], [4, 4, 2]]
