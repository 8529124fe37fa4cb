# A precedence file of a version this apart does not read.
precedence: 2
parts: [a, b]
directions: {up: [0, 0, 1]}
removal:
  a: [{after: [], along: [up]}]
