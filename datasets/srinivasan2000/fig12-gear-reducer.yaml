description: >
  Srinivasan & Gadh 2000, Fig. 12: the gear reducer (23 components C1-C23 and the fasteners
  J1-J4), targets {C2, C3, C4, C12, C13, C16, C20, C22} (section 4, Fig. 13). Stated: PIE's OS is
  C1, C2, C3, C4, C14, C13, C12, C15, C16, C23, C22, C21, C20 (13 removals), identified by
  (tau2 tau3 tau4 beta^3), (tau12 tau13 beta^2), (tau16 beta_2) and (tau20 tau22 beta^2); J1, J2, J3,
  J4 must go before C1, C14, C15, C23, giving 17 removals. The drawing is not in the text, so the
  rest is ours: C5 is the housing (fixed); the inner parts come out one after another
  from the bottom (C18, C17, C19, C9, C10, C11, C6, C7, C8) and the last two give every target a
  second route (C3, C16, C20, C22 via C7; C2, C4, C12, C13 via C8), so long that the stated OS is
  the shortest with and without the fasteners (the exact solver agrees: 13 and 17).
  Fig. 14's event counts for this assembly (MWP 293, PIE 49) depend on the drawing and are not
  reproduced.
precedence: 1
parts: [C1, C2, C3, C4, C5, C6, C7, C8, C9, C10, C11, C12, C13, C14, C15, C16, C17, C18, C19, C20, C21, C22, C23, J1, J2, J3, J4]
fixed: [C5]
fasteners: [J1, J2, J3, J4]
directions: {x+: [1, 0, 0], x-: [-1, 0, 0], y+: [0, 1, 0], y-: [0, -1, 0], z+: [0, 0, 1]}
removal:
  C1: [{after: [J1], along: [z+]}]
  C2: [{after: [C1], along: [z+]}, {after: [C8], along: [x+]}]
  C3: [{after: [C2], along: [z+]}, {after: [C7], along: [x-]}]
  C4: [{after: [C2], along: [z+]}, {after: [C8], along: [y+]}]
  C6: [{after: [C11], along: [x+]}]
  C7: [{after: [C6], along: [x-]}]
  C8: [{after: [C7], along: [y+]}]
  C9: [{after: [C19], along: [x+]}]
  C10: [{after: [C9], along: [y-]}]
  C11: [{after: [C10], along: [y-]}]
  C12: [{after: [C13], along: [z+]}, {after: [C8], along: [y-]}]
  C13: [{after: [C14], along: [z+]}, {after: [C8], along: [x-]}]
  C14: [{after: [J2], along: [z+]}]
  C15: [{after: [J3], along: [z+]}]
  C16: [{after: [C15], along: [z+]}, {after: [C7], along: [x+]}]
  C17: [{after: [C18], along: [x+]}]
  C18: [{after: [], along: [x+]}]
  C19: [{after: [C17], along: [y+]}]
  C20: [{after: [C21], along: [z+]}, {after: [C7], along: [y+]}]
  C21: [{after: [C22], along: [z+]}]
  C22: [{after: [C23], along: [z+]}, {after: [C7], along: [x-]}]
  C23: [{after: [J4], along: [z+]}]
  J1: [{after: [], along: [z+]}]
  J2: [{after: [], along: [z+]}]
  J3: [{after: [], along: [z+]}]
  J4: [{after: [], along: [z+]}]
