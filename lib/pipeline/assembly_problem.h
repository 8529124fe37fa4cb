// From an assembly and its blocking table to a planning Problem: which parts are fixed or
// targets, each part's tool and reference point (in metres). The pipeline's room, not planning's:
// solvers see the Problem, never the assembly's meshes.
#pragma once

#include "model/assembly.h"
#include "planning/problem_options.h"

#include <array>
#include <memory>

namespace apart {

// Tools: the tools file's entry for the part name, else for its product, else the assembly's
// `tool`, else the file's default, else the objective's start tool (a part that needs no special
// tool is taken with the one in hand). A tools-file name matching no part, and unknown fixed or
// target names, are input errors.
Problem make_problem(const Assembly& assembly, std::shared_ptr<const BlockingTable> table, const ProblemOptions& options);

// The part's reference point in metres: volume (2D: area) centroid of its placed geometry,
// centre of its bounding box, or its frame origin (the placement's translation).
std::array<double, 3> reference_point(const Assembly& assembly, const Part& part, ReferencePoint kind);

}  // namespace apart
