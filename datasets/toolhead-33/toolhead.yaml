# A 3D printer's direct-drive toolhead, 33 parts (toolhead.step, made for apart: README.md).
step: toolhead.step
joints: inferred       # 16 screws by name and thread fit; nozzle, heat break, coupler by their M6/M7
parts:
  carriage plate-1: {fixed: true}   # what the toolhead hangs from: the base
