# A six-line file whose number would take minutes to expand exactly.
units: mm
parts:
  - name: base
    box: [[0, 0, 0], [4, 4, 1e999999]]
