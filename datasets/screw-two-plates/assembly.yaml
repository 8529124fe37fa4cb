# A screw through two plates. The shank is square so that every contact is exact; it touches the
# walls of both holes, and the head rests on the top plate. The annotation says the screw is
# threaded into the bottom plate: it must be unscrewed before either plate can move.
units: mm
parts:
  - name: bottom_plate
    fixed: true
    pieces:
      - box: [[0, 0, 0], [15, 40, 10]]
      - box: [[25, 0, 0], [40, 40, 10]]
      - box: [[15, 0, 0], [25, 15, 10]]
      - box: [[15, 25, 0], [25, 40, 10]]
  - name: top_plate
    tool: gripper
    pieces:
      - box: [[0, 0, 10], [15, 40, 20]]
      - box: [[25, 0, 10], [40, 40, 20]]
      - box: [[15, 0, 10], [25, 15, 20]]
      - box: [[15, 25, 10], [25, 40, 20]]
  - name: screw
    tool: hex_key
    fastener: screw
    pieces:
      - box: [[10, 10, 20], [30, 30, 25]]  # head
      - box: [[15, 15, 0], [25, 25, 20]]   # shank
annotations:
  - threaded: [screw, bottom_plate]
