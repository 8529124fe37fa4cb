#include "step/brep_healing.h"

#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <ShapeExtend_Status.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeFix_Solid.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <cstdio>

namespace apart {
namespace {

size_t count(const TopoDS_Shape& shape, TopAbs_ShapeEnum kind) {
  size_t n = 0;
  for (TopExp_Explorer e(shape, kind); e.More(); e.Next()) ++n;
  return n;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

}  // namespace

size_t free_edges(const TopoDS_Shape& shape) {
  TopTools_IndexedDataMapOfShapeListOfShape faces_of;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, faces_of);
  size_t n = 0;
  for (int i = 1; i <= faces_of.Extent(); ++i) {
    const TopoDS_Edge& edge = TopoDS::Edge(faces_of.FindKey(i));
    if (BRep_Tool::Degenerated(edge)) continue;  // a cone's apex, a sphere's pole
    const TopTools_ListOfShape& faces = faces_of.FindFromIndex(i);
    // A seam (the one edge closing a cylinder's face) is used twice by its one face.
    if (faces.Extent() == 1 && !BRep_Tool::IsClosed(edge, TopoDS::Face(faces.First()))) ++n;
  }
  return n;
}

BrepHealing heal_brep(TopoDS_Shape& shape) {
  BrepHealing healing;
  healing.solids_before = count(shape, TopAbs_SOLID);
  healing.free_edges_before = free_edges(shape);
  BRepTools::Clean(shape);

  Handle(ShapeFix_Shape) fix = new ShapeFix_Shape(shape);
  fix->Perform();
  if (fix->Status(ShapeExtend_DONE) && !fix->Shape().IsNull()) {
    shape = fix->Shape();
    healing.steps.push_back("fix: OpenCASCADE's ShapeFix mended wires, edges or face orientations");
  }

  const size_t open = free_edges(shape);
  if (open > 0) {
    const double tolerance = std::max(1e-6, BRep_Tool::MaxTolerance(shape, TopAbs_VERTEX));
    BRepBuilderAPI_Sewing sewing(tolerance);
    sewing.Add(shape);
    sewing.Perform();
    const TopoDS_Shape sewn = sewing.SewedShape();
    const size_t left = sewn.IsNull() ? open : free_edges(sewn);
    if (left < open) {
      shape = sewn;
      healing.steps.push_back("sew: at the file's tolerance " + number(tolerance) + " mm, free edges " + std::to_string(open) +
                              " -> " + std::to_string(left));
    }
  }

  // Closed shells outside any solid (a surface model, or the shell sewing just made) bound solids.
  BRep_Builder builder;
  TopoDS_Compound healed;
  builder.MakeCompound(healed);
  size_t made = 0;
  for (TopExp_Explorer s(shape, TopAbs_SOLID); s.More(); s.Next()) builder.Add(healed, s.Current());
  for (TopExp_Explorer s(shape, TopAbs_SHELL, TopAbs_SOLID); s.More(); s.Next()) {
    const TopoDS_Shell& shell = TopoDS::Shell(s.Current());
    if (free_edges(shell) == 0) {
      ShapeFix_Solid solid_fix;
      const TopoDS_Solid solid = solid_fix.SolidFromShell(shell);
      if (!solid.IsNull()) {
        builder.Add(healed, solid);
        ++made;
        continue;
      }
    }
    builder.Add(healed, shell);
  }
  for (TopExp_Explorer f(shape, TopAbs_FACE, TopAbs_SHELL); f.More(); f.Next()) builder.Add(healed, f.Current());
  if (made > 0) {
    shape = healed;
    healing.steps.push_back("solids: " + std::to_string(made) + " closed shell" + (made == 1 ? "" : "s") +
                            " outside any solid made solid" + (made == 1 ? "" : "s"));
  }
  healing.solids_after = count(shape, TopAbs_SOLID);
  healing.free_edges_after = free_edges(shape);
  return healing;
}

}  // namespace apart
