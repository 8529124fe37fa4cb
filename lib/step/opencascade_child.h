// OpenCASCADE's STEP translation and its mesher dereference what its parser does not check (a
// LINE whose vector names no DIRECTION segfaulted in StepToGeom::MakeDirection: found by
// tests/fuzz/fuzz_step.cpp), so a hostile file could crash apart. These run that work in a
// forked child first; a child killed by a signal is reported, never a crash of apart.
//
// OpenCASCADE types stay out of this header (only the tools link OpenCASCADE; step_import.cpp
// is its one user).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

class TopoDS_Shape;

namespace apart {

// Runs `work` in a forked child. The signal's name when the child was killed by one; nothing
// when it ended otherwise (an exception there is left to the caller's own run to report) or when
// no child could be made.
std::optional<std::string> crash_in_a_child(const std::function<void()>& work);

// Runs `work` in a forked child and hands back the text it returns (the child's answer). `work`
// may call `stage(c)` to say where it is: the last stage said is kept, to name where a killed
// child was. `text` is none when the child was killed (`signal` names the signal), ended without
// its whole answer (an exception) or could not be made (`isolated` false).
struct ChildAnswer {
  bool isolated = false;
  std::optional<std::string> text;
  std::string signal;
  char last_stage = 0;
};
ChildAnswer answer_of_a_child(const std::function<std::string(const std::function<void(char)>& stage)>& work);

struct ChildMeshing {
  bool isolated = false;  // false: no child could be made, nothing was meshed
  // When the child was killed by a signal: the signal's name (else empty) and which shape it
  // was meshing.
  std::string signal;
  std::optional<size_t> crashed_on;
  // What the mesher said of a shape, for people (its retries), by shape index.
  std::vector<std::pair<size_t, std::string>> notes;
};

// Meshes each shape in order with `mesh_one` (BRepMesh_IncrementalMesh: it leaves a
// triangulation on the shape's faces, and returns a note for people or "") in a forked child, and attaches the child's face triangulations (nodes, triangles,
// deflection) to the same faces here: afterwards BRep_Tool::Triangulation reads as if the
// mesher had run in this process. Two children share the shapes (both cores), each streaming
// its own. When one crashes on shape i (the lowest such i where both do), what it meshed before i
// and what the other meshed are attached, none of its own after i.
using Mesher = std::function<std::string(const TopoDS_Shape&)>;
ChildMeshing mesh_in_a_child(const std::vector<TopoDS_Shape>& shapes, const Mesher& mesh_one);

}  // namespace apart
