# One part whose solid pinches along an edge (edge-pinched-blocks.obj): a defect as read, a sound
# solid after `--repair pinches`, which splits the edge, one copy per wedge of solid.
units: mm
parts:
  - name: pinched
    mesh: edge-pinched-blocks.obj
