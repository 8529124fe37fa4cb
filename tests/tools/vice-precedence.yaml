# A relations-only example (a small vice): the handle comes out first, then the screw, then the
# jaw lifts off the fixed body.
precedence: 1
parts: [jaw, screw, handle, body]
fixed: [body]
tools: {screw: screwdriver}
points: {jaw: [0.1, 0, 0], screw: [0.2, 0, 0], handle: [0.3, 0, 0]}
directions: {up: [0, 0, 1], out: [1, 0, 0]}
removal:
  handle: [{after: [], along: [out]}]
  screw: [{after: [handle], along: [out]}]
  jaw: [{after: [screw], along: [up]}]
