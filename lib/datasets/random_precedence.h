// Random precedence problems, feasible by construction: a hidden removal order is drawn, and
// each part is blocked along each direction by every other part with a given probability,
// except along one direction where only parts before it in the hidden order may block it (so
// the hidden order is a plan). Random tools and reference points (metres, in the unit cube).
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
};

PrecedenceModel random_precedence(const RandomPrecedenceOptions& options);

}  // namespace apart::datasets
