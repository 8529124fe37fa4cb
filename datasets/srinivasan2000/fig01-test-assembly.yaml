description: >
  Srinivasan & Gadh 2000, Fig. 1: the test assembly of 9 components (sections 1 and 3.1, Fig. 7).
  The figure's drawing is not in the text; the relations below are the ones the text states:
  C1, C2, C7, C9 can leave at once (C_b); C3 leaves once C2 or C4 is gone; C4 once C1 is gone;
  C5 once C4 or C6 is gone; C6 once C7 is gone (Fig. 7's waves: tau3 = C3; C2, C4; C1 and
  tau5 = C5; C4, C6; C1, C7; beta levels C3: 2, C5: 3, C4: 2, C1: 1). C8 waits for C9 (our
  choice: the complete sequence C9, C7, C1, C2, C8, C6, C4, C3, C5 needs C8 freed by a first-round
  part). The directions are ours too (the paper works on the Gaussian circle; only the relations
  matter to the removal count).
precedence: 1
parts: [C1, C2, C3, C4, C5, C6, C7, C8, C9]
directions: {up: [0, 1, 0], down: [0, -1, 0], left: [-1, 0, 0], right: [1, 0, 0]}
removal:
  C1: [{after: [], along: [up]}]
  C2: [{after: [], along: [up]}]
  C3: [{after: [C2], along: [up]}, {after: [C4], along: [left]}]
  C4: [{after: [C1], along: [up]}]
  C5: [{after: [C4], along: [up]}, {after: [C6], along: [right]}]
  C6: [{after: [C7], along: [up]}]
  C7: [{after: [], along: [up]}]
  C8: [{after: [C9], along: [down]}]
  C9: [{after: [], along: [down]}]
