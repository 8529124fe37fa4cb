// STEP files written here with OpenCASCADE for the tests that need a B-rep a dataset lacks (an
// insert pressed into a printed body): named solids, boxes less cylinders and cylinder tubes, as
// a CAD system exports them (one product per part under a root assembly).
#pragma once

#include <string>
#include <vector>

class TopoDS_Shape;

namespace apart::test {

struct StepSolid {
  std::string name;
  // A box [lo, hi], less the cylinder holes; or, with no box, a tube (outer, inner radius).
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  struct Cylinder {
    double x, y, z_from, z_to, radius;
  };
  std::vector<Cylinder> holes;
  bool tube = false;
  double centre[2] = {0, 0}, z_from = 0, z_to = 0, outer = 0, inner = 0;
  // With no box and no tube, a solid cylinder (centre, z_from to z_to, outer radius).
  bool cylinder = false;
  // How the B-rep is written, as exporters do: "solid"; "shell" (its closed shell, no solid: a
  // surface model); "loose faces" (each face with edges of its own: unsewn); "open" (loose
  // faces less the last); "reversed face" (a solid whose first face points inwards).
  std::string brep = "solid";
};

// The B-rep of `solid` as written (the shape write_step puts in the file).
TopoDS_Shape written_brep(const StepSolid& solid);

// Writes `path` (AP214, names kept); throws std::runtime_error where OpenCASCADE fails.
void write_step(const std::string& path, const std::vector<StepSolid>& solids);

}  // namespace apart::test
