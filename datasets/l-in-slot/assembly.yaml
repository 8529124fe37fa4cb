# A non-convex L-shaped part (two convex pieces) in a U-shaped channel closed at one end.
units: mm
parts:
  - name: channel
    fixed: true
    pieces:
      - box: [[0, 0, 0], [40, 30, 10]]    # floor
      - box: [[0, 0, 10], [40, 10, 30]]   # side wall y-
      - box: [[0, 20, 10], [40, 30, 30]]  # side wall y+
      - box: [[40, 0, 0], [45, 30, 30]]   # end wall x+
  - name: l_part
    tool: gripper
    pieces:
      - box: [[0, 10, 10], [40, 20, 20]]   # foot lying in the channel
      - box: [[30, 10, 20], [40, 20, 40]]  # upright arm, sticking out of the channel
