// A planning Problem straight from a precedence file (precedence/and_or.h): the same solvers on
// relations a paper states without geometry.
#pragma once

#include "planning/problem_options.h"
#include "precedence/and_or.h"

namespace apart {

// Fixed parts: the file's and the options'; tools: the tools file's entry (by part or product),
// else the file's, else the start tool; reference points: the file's (metres).
Problem make_problem(const PrecedenceModel& model, const ProblemOptions& options);

}  // namespace apart
