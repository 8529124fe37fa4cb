# One part whose solid pinches at a point (pinched-blocks.obj): a defect as read, a sound solid
# after `--repair pinches`, which splits the vertex, one copy per fan.
units: mm
parts:
  - name: pinched
    mesh: pinched-blocks.obj
