units: mm
parts:
  - name: t
    mesh: nan-binary.ply
