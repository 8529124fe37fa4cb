// The assembly model: parts with solids, placements and the metadata planners use.
//
// A part is rigid. Its geometry is one or more solids (closed triangle meshes in 3D, simple
// polygons in 2D); several solids are one rigid body, their union (a STEP product made of
// several bodies, or a part given as convex pieces). Geometry is kept as given (local frame)
// and placed once into assembly coordinates, exactly.
#pragma once

#include "model/mesh.h"

#include <array>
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
// With an `axis` (the sense in which the fastener unscrews out), unscrewing is a move too: along
// that direction `second` no longer blocks `first` (its thread, tessellated or modelled as an
// interference, would); other parts still do (blocking/blocking_table.h, apply_annotations).
// Kind "fit": `first` sits in `second` (a press fit, a spigot in its recess, or the seat a
// simplified CAD model leaves solid) and leaves it only along `axis`, which it must have: in
// every other direction `second` blocks `first`, and `first` blocks `second` but along -axis.
// Their overlap is meant to be there (beyond the seeds, which have no fits).
// Kind "clip": `first` is a spring clip on `second`: their overlap is the clip's spring (its
// preload), so `second` does not block `first` in any direction (the clip is pulled off the way
// the rest of the assembly lets it go), and `first` blocks `second` in every direction (what it
// holds stays until it is off). No axis (beyond the seeds).
// Kind "pass": neither part blocks the other in any direction: an overlap read as modelling
// (two alternatives overlaid, a part drawn into another that no motion frees), as the last
// reading of an unexplained overlap (pipeline/overlap_units.h). Set by apart, never stated.
struct Annotation {
  std::string kind;
  std::string first, second;
  int line = 0;
  std::optional<Vec3> axis;
  friend bool operator==(const Annotation&, const Annotation&) = default;
};

// Whether an annotation states that its two parts' overlap is meant (a thread, a fit, a clip),
// or read as passing through.
inline bool explains_overlap(const Annotation& a) {
  return a.kind == "threaded" || a.kind == "fit" || a.kind == "clip" || a.kind == "pass";
}

// A cylindrical face group of a part's B-rep, as a STEP file states it (floating point, placed in
// assembly coordinates): the faces of one part on one cylinder (same axis line, radius and side),
// with their axial extent and the angle they cover. Evidence for joint inference only
// (geometry/coaxial_fits.h); the exact checks and blocking never read it.
struct CadCylinder {
  std::array<double, 3> origin{};  // a point of the axis
  std::array<double, 3> axis{};    // unit direction of the axis
  double radius = 0;
  double from = 0, to = 0;         // axial extent: origin + t * axis for t in [from, to]
  double span = 0;                 // angle covered, radians (2 pi for a whole cylinder)
  bool outer = true;               // material inside (a shaft, a screw) or outside (a bore, a hole)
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
  std::vector<CadCylinder> cylinders; // from a STEP B-rep; empty for meshes and hand-written parts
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
  std::vector<std::string> targets;   // the file's selective-disassembly targets (`targets:`); --targets wins
  std::optional<Rational> clearance;  // clearance to apply (from the file), then the one applied; none: none
  // Parts that touched or overlapped before the clearance separated them, by name (recorded only
  // when asked: connected states count them as in contact).
  std::vector<std::pair<std::string, std::string>> touching_before_clearance;
  std::optional<Rational> contact_gap;  // the contact gap applied (connected states), if any
  // STEP input: each subassembly instance of the product tree ("Product-N") and the parts it
  // holds, for people (apart inspect) and for keeping one together (step/step_import.h).
  struct Subassembly {
    std::string name;
    std::vector<std::string> parts;
    friend bool operator==(const Subassembly&, const Subassembly&) = default;
  };
  std::vector<Subassembly> step_subassemblies;
  // STEP input: the largest distance between a face and its triangles that the mesher measured
  // (mm; 0 for other inputs). Two mating faces tessellated apart overlap by up to about this much.
  double chord_error = 0;
  // Inferred joints a file over a STEP turns down (`drop_joints: [[screw, part], ...]`, either
  // order), with the file's line of each: the rest of the inference is kept (geometry/joints.h).
  struct DroppedJoint {
    std::string first, second;
    int line = 0;
    friend bool operator==(const DroppedJoint&, const DroppedJoint&) = default;
  };
  std::vector<DroppedJoint> dropped_joints;
  // Parts that interpenetrate with no joint to explain it, planned as one unit each when asked
  // (pipeline/overlap_units.h): the unit's part name, its members' names, and the exact volume of
  // their overlaps.
  struct OverlapPair {
    std::string first, second;
    Rational volume;
    std::string where;  // near where, for people (may be empty)
    friend bool operator==(const OverlapPair&, const OverlapPair&) = default;
  };
  struct OverlapUnit {
    std::string name;
    std::vector<std::string> parts;
    std::vector<OverlapPair> pairs;  // the unexplained overlaps that made it
    Rational volume() const {        // of those overlaps, exact
      Rational sum = 0;
      for (const OverlapPair& p : pairs) sum += p.volume;
      return sum;
    }
    friend bool operator==(const OverlapUnit&, const OverlapUnit&) = default;
  };
  std::vector<OverlapUnit> overlap_units;
  // The unexplained overlaps read as passing through instead (InputOptions::overlaps_pass): each
  // pair has a "pass" annotation.
  std::vector<OverlapPair> passing_overlaps;
  // Inserts left in the part they are seated in (InputOptions::inserts_stay, pipeline/
  // seated_inserts.h): a mechanic does not heat a heat-set insert out to take a product apart, so
  // the insert's solids become its host's. The joint stage records each seat; the seating stage
  // merges them. `host` follows the host into a unit.
  struct SeatedInsert {
    std::string insert, host;
    std::string evidence;  // why this host (the joint inference's words, or "stated")
    Rational overlap;      // their overlap before any clearance (0 where none was measured)
    friend bool operator==(const SeatedInsert&, const SeatedInsert&) = default;
  };
  std::vector<SeatedInsert> seated_inserts;
  // The overlaps the joint inference saw, before any clearance (recorded only when joints are
  // inferred): with the ones left after it, what tells a tessellation sliver (gone at the
  // clearance) from a joint or an unexplained overlap (apart inspect's classes).
  std::vector<OverlapPair> overlaps_before_clearance;

  std::optional<size_t> find(const std::string& part_name) const;
  const OverlapUnit* unit_named(const std::string& part_name) const;  // the unit that part is, or null
};

// Removes the named parts (and annotations naming them): the documented way to set aside a
// part whose geometry cannot be repaired. Throws InputError for a name the assembly lacks.
void exclude_parts(Assembly& assembly, const std::vector<std::string>& names);

// Applies every part's placement exactly to its geometry.
void place_geometry(Assembly& assembly);

// The box of a part's placed solids; none for a part without a vertex.
std::optional<Box3> placed_box(const Part& part);

// Metres per unit for a unit name (mm, cm, m, in, ft, um); nullopt for an unknown unit.
std::optional<Rational> metres_per_unit(const std::string& unit);

}  // namespace apart
