#include "geometry/convex_pieces.h"

#include "core/error.h"
#include "model/check_topology.h"

namespace apart {

std::vector<ConvexPiece> convex_pieces(const Part& part, int dimension, const std::string& source) {
  std::vector<ConvexPiece> pieces;
  if (dimension == 2) {
    for (const Polygon2& polygon : part.placed_polygons) {
      auto lift = [](const Vec2& p) { return Vec3{p.x, p.y, 0}; };
      if (part.convex_pieces || reflex_corner(polygon) < 0) {
        ConvexPiece piece;
        for (const Vec2& p : polygon.vertices) piece.vertices.push_back(lift(p));
        pieces.push_back(std::move(piece));
        continue;
      }
      std::vector<std::array<Vec2, 3>> triangles;
      if (!triangulate_polygon(polygon, triangles))
        throw_input_error(source, part.line, "part '" + part.name + "': polygon cannot be split into convex pieces");
      for (const auto& t : triangles) pieces.push_back({{lift(t[0]), lift(t[1]), lift(t[2])}});
    }
    return pieces;
  }
  for (size_t s = 0; s < part.placed_solids.size(); ++s) {
    const TriangleMesh& mesh = part.placed_solids[s];
    // Convexity and decomposition presume a closed, outward solid.
    if (Findings defects = check_mesh_topology(mesh); !defects.empty()) {
      Finding& first = defects.front();
      first.part = part.name, first.solid = static_cast<int>(s);
      throw_input_error(source, part.line, first.describe() + "; blocking needs sound solids (see apart inspect; `repair`, `exclude`)");
    }
    if (part.convex_pieces || is_convex(mesh)) {
      pieces.push_back({mesh.vertices});
      continue;
    }
    std::vector<ConvexPiece> parts_of_solid;
    try {
      parts_of_solid = decompose_solid(mesh);
    } catch (const std::exception& e) {
      throw_input_error(source, part.line,
                        "part '" + part.name + "': exact convex decomposition failed (" + e.what() +
                            "); give the part as convex pieces in the assembly file");
    }
    pieces.insert(pieces.end(), parts_of_solid.begin(), parts_of_solid.end());
  }
  return pieces;
}

}  // namespace apart
