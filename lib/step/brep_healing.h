// Healing of a product's B-rep where its tessellation would not be a closed solid (issue 35):
// faces that bound no solid (a surface model, an open shell), faces whose edges are not shared
// (unsewn: each face meshes its own edge, and the mesh has gaps), faces turned the wrong way.
//
//   fix      OpenCASCADE's ShapeFix_Shape: wires, edges and shell orientation
//   sew      BRepBuilderAPI_Sewing at the file's own tolerance (the largest its vertices state,
//            at least OpenCASCADE's default 1e-6 mm): faces whose edges meet within it share them
//   solids   each closed shell that is in no solid becomes one (ShapeFix_Solid, outward)
//
// The tolerance is the B-rep's, before any mesh: the exact part of apart starts at the
// tessellation, which is checked again as every mesh is. Each step says what it changed.
#pragma once

#include <string>
#include <vector>

class TopoDS_Shape;

namespace apart {

struct BrepHealing {
  std::vector<std::string> steps;  // what each step did, for people; empty: nothing to do
  size_t solids_before = 0, solids_after = 0;
  size_t free_edges_before = 0, free_edges_after = 0;  // edges on one face only
};

// Free (unshared) edges of the faces of `shape` that lie in a shell or a solid or alone.
size_t free_edges(const TopoDS_Shape& shape);

// Heals `shape` in place (its triangulations are dropped: mesh it again).
BrepHealing heal_brep(TopoDS_Shape& shape);

}  // namespace apart
