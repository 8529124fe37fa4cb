#include "model/finding.h"

namespace apart {

const char* to_string(Defect defect) {
  switch (defect) {
    case Defect::open_boundary: return "open boundary";
    case Defect::nonmanifold_edge: return "non-manifold edge";
    case Defect::nonmanifold_vertex: return "non-manifold vertex";
    case Defect::inconsistent_orientation: return "inconsistent orientation (flipped face)";
    case Defect::inward_orientation: return "inward orientation";
    case Defect::degenerate_face: return "degenerate face";
    case Defect::not_convex: return "declared convex piece is not convex";
    case Defect::not_simple_polygon: return "polygon is not simple";
    case Defect::clockwise_polygon: return "clockwise polygon";
    case Defect::self_intersection: return "self-intersection";
    case Defect::overlap: return "parts overlap";
  }
  return "unknown defect";
}

std::string Finding::describe() const {
  std::string line = "part '" + part + "'";
  line += " solid " + std::to_string(solid);
  line += ": ";
  line += to_string(defect);
  if (!detail.empty()) line += " (" + detail + ")";
  if (!where.empty()) line += " at " + where;
  return line;
}

}  // namespace apart
