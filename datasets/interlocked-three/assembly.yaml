# Three parts, none of which (and no pair of which) can be translated away from the rest:
# a cup with an inward lip, a core block on its floor and a lid under the lip.
units: mm
parts:
  - name: cup
    pieces:
      - box: [[0, 0, 0], [50, 50, 10]]     # floor
      - box: [[0, 0, 10], [10, 50, 40]]    # wall x-
      - box: [[40, 0, 10], [50, 50, 40]]   # wall x+
      - box: [[10, 0, 10], [40, 10, 40]]   # wall y-
      - box: [[10, 40, 10], [40, 50, 40]]  # wall y+
      - box: [[0, 0, 40], [15, 50, 45]]    # lip x-
      - box: [[35, 0, 40], [50, 50, 45]]   # lip x+
      - box: [[15, 0, 40], [35, 15, 45]]   # lip y-
      - box: [[15, 35, 40], [35, 50, 45]]  # lip y+
  - name: core
    box: [[10, 10, 10], [40, 40, 30]]
  - name: lid
    box: [[10, 10, 30], [40, 40, 40]]
