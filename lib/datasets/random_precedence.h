// Random precedence problems, feasible by construction: a hidden removal order is drawn, and
// each part is blocked along each direction by every other part with a given probability,
// except along one direction where only parts before it in the hidden order may block it (so
// the hidden order is a plan). Random tools and reference points (metres, in the unit cube).
// One-dependent (Srinivasan & Gadh 2000's assumption 3): each direction of a part is instead
// either closed (blocked by every other part, with probability `density`) or blocked by one
// random part; along the hidden-order direction that part comes earlier, or there is none for
// the first part and, with probability `density`, for the others.
#pragma once

#include "precedence/and_or.h"

#include <cstddef>

namespace apart::datasets {

struct RandomPrecedenceOptions {
  size_t parts = 10;
  size_t directions = 6;  // the axis directions first, then cube directions
  double density = 0.2;   // probability that a part blocks another along a direction
  size_t tools = 3;
  unsigned seed = 1;
  bool one_dependent = false;
  size_t targets = 0;  // this many random parts become the model's targets (0: complete disassembly)
};

PrecedenceModel random_precedence(const RandomPrecedenceOptions& options);

}  // namespace apart::datasets
