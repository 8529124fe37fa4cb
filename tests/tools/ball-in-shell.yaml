# Issue 34: a ball in a hollow shell's closed cavity. Nothing overlaps (inspect: valid); nothing
# can come out either: proven infeasible (exit 4), not refused as overlapping.
units: mm
parts:
  - name: shell
    solids:
      - mesh:
          vertices: [[0,0,0],[10,0,0],[10,10,0],[0,10,0],[0,0,10],[10,0,10],[10,10,10],[0,10,10],
                     [2,2,2],[8,2,2],[8,8,2],[2,8,2],[2,2,8],[8,2,8],[8,8,8],[2,8,8]]
          faces: [[0,2,1],[0,3,2],[4,5,6],[4,6,7],[0,1,5],[0,5,4],[1,2,6],[1,6,5],[2,3,7],[2,7,6],[3,0,4],[3,4,7],
                  [8,9,10],[8,10,11],[12,14,13],[12,15,14],[8,13,9],[8,12,13],[9,14,10],[9,13,14],[10,15,11],[10,14,15],[11,12,8],[11,15,12]]
  - name: ball
    box: [[3, 3, 3], [7, 7, 7]]
