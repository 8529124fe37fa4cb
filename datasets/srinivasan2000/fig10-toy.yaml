description: >
  Srinivasan & Gadh 2000, Fig. 10: the toy assembly (6 components), targets {C3, C4}. Stated:
  disjoint sequences {C1, C2, C3} and {C6, C5, C4}; MWP has {C1, C2, C3, C4} at T = 1, PIE at
  T = 2 by a phi-3 event at C2 (tau3, tau4, beta^2): so C3 leaves once C2 is gone, C2 once C1 is
  gone, C4 once C3 or C5 is gone, C5 once C6 is gone. Our choices: C2 also leaves once C4 is gone
  and C5 once C1 is gone (the fewest further relations under which Fig. 14's counts, 8 and 6,
  come out; found by enumerating the relations the text leaves open).
precedence: 1
parts: [C1, C2, C3, C4, C5, C6]
directions: {x+: [1, 0, 0], x-: [-1, 0, 0], y+: [0, 1, 0], y-: [0, -1, 0]}
removal:
  C1: [{after: [], along: [y+]}]
  C2: [{after: [C1], along: [y+]}, {after: [C4], along: [x+]}]
  C3: [{after: [C2], along: [y+]}]
  C4: [{after: [C3], along: [y+]}, {after: [C5], along: [y-]}]
  C5: [{after: [C6], along: [y-]}, {after: [C1], along: [x-]}]
  C6: [{after: [], along: [y-]}]
