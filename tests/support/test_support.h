// Helpers shared by the tests: paths to shipped datasets and scratch files for bad inputs.
#pragma once

#include "model/assembly.h"
#include "planning/problem.h"

#include <random>
#include <string>
#include <utility>
#include <vector>

namespace apart::test {

std::string dataset(const std::string& relative);  // path under datasets/

// A fresh scratch directory per test (removed at the start of the next run of that test).
std::string scratch_dir();
// Writes `content` into scratch_dir()/name and returns the path.
std::string write_file(const std::string& name, const std::string& content);

// The unit right-corner tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), closed and outward.
TriangleMesh tetrahedron();

// `count` non-overlapping axis-aligned boxes with integer corners in [0, span + 4]^3 (sides 1 to
// 4), each a part "bK" of a 3D assembly; `boxes` gets their corners.
Assembly random_boxes(std::mt19937& rng, size_t count, int span, std::vector<std::pair<Vec3, Vec3>>& boxes);

// A random planning problem of 3-8 parts on 1-4 random cells: random blocking (some of it local),
// three tools, random points and penalty, sometimes a fixed part, targets or the local scope.
Problem random_planning_problem(std::mt19937& rng, ObjectiveKind kind);

// The message of the InputError a callable throws, or "" if it throws none.
template <typename F>
std::string input_error_of(F&& f);

}  // namespace apart::test

#include "core/error.h"

template <typename F>
std::string apart::test::input_error_of(F&& f) {
  try {
    f();
  } catch (const apart::InputError& e) {
    return e.what();
  }
  return "";
}
