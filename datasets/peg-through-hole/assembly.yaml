# A square peg through a square hole of a block given as one non-convex mesh (genus 1, OFF file).
units: mm
parts:
  - name: block
    mesh: block.off
    fixed: true
  - name: peg
    box: [[10, 10, -5], [20, 20, 25]]
    tool: gripper
