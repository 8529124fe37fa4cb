// The assembly model: parts with solids, placements and the metadata planners use.
//
// A part is rigid. Its geometry is one or more solids (closed triangle meshes in 3D, simple
// polygons in 2D); several solids are one rigid body, their union (a STEP product made of
// several bodies, or a part given as convex pieces). Geometry is kept as given (local frame)
// and placed once into assembly coordinates, exactly.
#pragma once

#include "model/mesh.h"

#include <optional>
#include <string>
#include <vector>

namespace apart {

struct Placement {
  Mat3 rotation = Mat3::identity();  // exact rotation (checked on load)
  Vec3 translation{0, 0, 0};
  friend bool operator==(const Placement&, const Placement&) = default;
  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
};

// A contact annotation between two named parts. kind "threaded": `first` is the screw (or bolt)
// and `second` the part it is threaded into: geometry may let the screw slide out along its
// axis, the annotation says it must be unscrewed first (Srinivasan & Gadh 2000, Costa 2018).
struct Annotation {
  std::string kind;
  std::string first, second;
  int line = 0;
  friend bool operator==(const Annotation&, const Annotation&) = default;
};

struct Part {
  std::string name;
  std::vector<TriangleMesh> solids;   // 3D, local frame
  std::vector<Polygon2> polygons;     // 2D, local frame
  bool convex_pieces = false;         // every solid (polygon) is declared convex: a convex decomposition
  Placement placement;
  std::string tool;                   // tool that removes it (tool-change cost); empty: none given
  bool fixed = false;                 // never removed (a base or fixture)
  std::string fastener;               // fastener kind (screw, bolt, nut, pin, circlip, ...); empty: none
  int line = 0;                       // where the part is defined in the assembly file

  // Geometry in assembly coordinates, filled by place_geometry().
  std::vector<TriangleMesh> placed_solids;
  std::vector<Polygon2> placed_polygons;

  size_t triangle_count() const;
};

struct Assembly {
  std::string source;                 // the file it was read from
  int dimension = 3;
  std::string units = "mm";
  std::vector<Part> parts;
  std::vector<Annotation> annotations;
  std::vector<std::string> repairs;   // repairs to apply on load (geometry/repair.h), by name
  // Candidate removal directions read from a CAD model (plane normals, cylinder and cone axes,
  // both senses): the analogue of Costa 2018's mate directions. Empty for hand-written files
  // unless given as `directions:`.
  std::vector<Vec3> candidate_directions;
  std::vector<std::string> excluded;  // parts left out by exclude_parts, by name
  std::string clearance;              // clearance to apply (from the file), then the one applied; "" for none
  // Parts that touched or overlapped before the clearance separated them, by name (recorded only
  // when asked: connected states count them as in contact).
  std::vector<std::pair<std::string, std::string>> touching_before_clearance;

  std::optional<size_t> find(const std::string& part_name) const;
};

// Removes the named parts (and annotations naming them): the documented way to set aside a
// part whose geometry cannot be repaired. Throws InputError for a name the assembly lacks.
void exclude_parts(Assembly& assembly, const std::vector<std::string>& names);

// Applies every part's placement exactly to its geometry.
void place_geometry(Assembly& assembly);

// Metres per unit for a unit name (mm, cm, m, in, ft, um); nullopt for an unknown unit.
std::optional<Rational> metres_per_unit(const std::string& unit);

}  // namespace apart
