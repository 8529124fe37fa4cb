# 1 mm boxes and a clearance of 1000 (mm instead of um?): refused, not cut down quietly.
units: mm
clearance: 1000
parts:
  - name: a
    box: [[0,0,0],[1,1,1]]
  - name: b
    box: [[1,0,0],[2,1,1]]
