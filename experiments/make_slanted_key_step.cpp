// Writes datasets/slanted-key/slanted-key.step: a block with a blind pocket of square section
// slanted along (1, 1, 2), a key of square section lying loose in it (1 mm of play on every
// side, 2 mm below it), and a cover resting on the block over the pocket. Made for apart (issue
// 36): the key leaves only within a thin cone about (1, 1, 2), which holds none of the 26 cube
// directions and none of the model's plane normals (the pocket's walls are perpendicular to it,
// the block's faces are the axes'), so a plan on the CAD and cube directions lifts the cover and
// stops, and a plan on continuous direction cells finds the key's way out.
//
//   build/experiments/make_slanted_key_step datasets/slanted-key/slanted-key.step
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <TopoDS.hxx>

#include "named_parts_step.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace {

// The prism swept by the square [lo, hi]^2 at height z along (s, s, 2 s).
TopoDS_Shape slanted_square_prism(double lo, double hi, double z, double s) {
  BRepBuilderAPI_MakePolygon square(gp_Pnt(lo, lo, z), gp_Pnt(hi, lo, z), gp_Pnt(hi, hi, z), gp_Pnt(lo, hi, z), true);
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(square.Wire(), true).Face();
  return BRepPrimAPI_MakePrism(face, gp_Vec(s, s, 2 * s)).Shape();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_slanted_key_step OUT.step\n");
    return 2;
  }
  // The pocket: the square [20, 30]^2 at z = 4 swept up past the block's top (z = 20), where it
  // spans [28, 38]^2. The key: [22, 30]^2 at z = 6 to z = 18 ([28, 36]^2 there), 1 from each wall
  // at every height, 2 above the pocket's floor and 2 below the block's top.
  BRepAlgoAPI_Cut block(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(60, 60, 20)).Shape(), slanted_square_prism(20, 30, 4, 9));
  if (!block.IsDone()) throw std::runtime_error("cut failed");
  const std::vector<std::pair<std::string, TopoDS_Shape>> parts = {
      {"block", block.Shape()},
      {"slanted key", slanted_square_prism(22, 30, 6, 6)},
      {"cover", BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 20), gp_Pnt(60, 60, 24)).Shape()},
  };

  if (!write_named_parts(argv[1], "slanted key", parts)) {
    std::fprintf(stderr, "make_slanted_key_step: could not write %s\n", argv[1]);
    return 1;
  }
  std::printf("%zu parts written to %s\n", parts.size(), argv[1]);
  return 0;
}
