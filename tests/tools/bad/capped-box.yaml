units: mm
parts:
  - name: capped
    mesh: capped-box.obj
