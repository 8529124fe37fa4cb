# A fit annotation naming a part the assembly does not have (cli.bad.fit_unknown_part).
units: mm
parts:
  - {name: plate, box: [[0, 0, 0], [10, 10, 1]], fixed: true}
  - {name: pin, box: [[4, 4, 0], [6, 6, 4]]}
annotations:
  - {fit: [pin, plat], axis: [0, 0, 1]}
