description: >
  Srinivasan & Gadh 2000, Fig. 8: the wheel support (7 components) with targets {C5, C6, C7}
  (sections 3.1 and 3.2, Fig. 11). Stated: each target's disjoint sequence is {C4, Cx} (C4 can
  leave at once; C5, C6, C7 in beta_2) and at T = 1 the waves meet at C4 (tau5, tau6, tau7), at C5
  (tau5, tau6), at C6 (tau5, tau6, tau7) and at C7 (tau6, tau7): C5 leaves once C4 or C6 is gone,
  C6 once C4, C5 or C7 is gone, C7 once C4 or C6 is gone. C1, C2, C3 (not in the text's events)
  can leave at once, our choice.
precedence: 1
parts: [C1, C2, C3, C4, C5, C6, C7]
directions: {x+: [1, 0, 0], x-: [-1, 0, 0], y+: [0, 1, 0], y-: [0, -1, 0], z+: [0, 0, 1]}
removal:
  C1: [{after: [], along: [z+]}]
  C2: [{after: [], along: [z+]}]
  C3: [{after: [], along: [z+]}]
  C4: [{after: [], along: [x+]}]
  C5: [{after: [C4], along: [x+]}, {after: [C6], along: [x-]}]
  C6: [{after: [C4], along: [x+]}, {after: [C5], along: [y+]}, {after: [C7], along: [y-]}]
  C7: [{after: [C4], along: [x+]}, {after: [C6], along: [x-]}]
