# A generated assembly file may hold nothing but `generate`.
generate: {family: cube_grid, k: 2}
parts:
  - {name: box, mesh: box.off}
