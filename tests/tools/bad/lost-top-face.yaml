# One part whose top face the tessellation lost (lost-top-face.obj): an open solid as read, a
# sound one after `--repair holes`, which closes the 24-edge loop with that face, exactly.
units: mm
parts:
  - name: comb
    mesh: lost-top-face.obj
