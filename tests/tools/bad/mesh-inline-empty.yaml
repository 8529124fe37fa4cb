units: mm
parts:
  - name: a
    mesh: {vertices: [], faces: []}
