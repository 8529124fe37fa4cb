description: >
  Srinivasan & Gadh 2000, Fig. 3: the machine vice of 7 components (sections 2.2 to 2.4, Figs. 5
  and 6). Stated: C2 is threaded into C4 (AC_4^2 = NULL: C2 must go before C4), D_1 = TRUE,
  D_2 = FALSE, RI_2^1, RI_4^2, not RI_4^3, RI_5^2; beta: C1 in beta_1, C2 in beta_2; targets
  {C4, C5} give {C1, C2, C4, C5}. Our choices: C5 also leaves once C7 is gone (with C5 freed by
  C2 alone, Fig. 14's PIE count would be 5, not 4); C3, C6, C7 can leave at once.
precedence: 1
parts: [C1, C2, C3, C4, C5, C6, C7]
directions: {x+: [1, 0, 0], x-: [-1, 0, 0], y+: [0, 1, 0], y-: [0, -1, 0]}
removal:
  C1: [{after: [], along: [x+]}]
  C2: [{after: [C1], along: [x+]}]
  C3: [{after: [], along: [y+]}]
  C4: [{after: [C2], along: [y+]}]
  C5: [{after: [C2], along: [y+]}, {after: [C7], along: [x-]}]
  C6: [{after: [], along: [y-]}]
  C7: [{after: [], along: [x-]}]
