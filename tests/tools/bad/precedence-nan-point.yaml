# A reference point that is not a number to plan with.
precedence: 1
parts: [a, b]
fixed: [b]
points: {a: [.nan, 0, 0]}
directions: {up: [0, 0, 1]}
removal:
  a: [{after: [], along: [up]}]
