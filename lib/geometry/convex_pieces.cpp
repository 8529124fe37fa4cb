#include "geometry/convex_pieces.h"

#include "core/error.h"
#include "model/check_topology.h"

namespace apart {

std::vector<ConvexPiece> convex_pieces(const Part& part, int dimension, const std::string& source) {
  std::vector<ConvexPiece> pieces;
  if (dimension == 2) {
    for (const Polygon2& polygon : part.placed_polygons) {
      std::vector<Vec3> lifted;
      std::vector<uint32_t> ring;
      for (const Vec2& p : polygon.vertices) {
        ring.push_back(static_cast<uint32_t>(lifted.size()));
        lifted.push_back({p.x, p.y, 0});
      }
      bool convex = part.convex_pieces;
      for (size_t i = 0; i < ring.size() && !convex; ++i) {
        // Convex when no corner turns clockwise (exact).
        const Vec3 &a = lifted[i], &b = lifted[(i + 1) % ring.size()], &c = lifted[(i + 2) % ring.size()];
        if (cross(b - a, c - b).z < 0) break;
        if (i + 1 == ring.size()) convex = true;
      }
      if (convex) {
        pieces.push_back({lifted});
        continue;
      }
      std::vector<std::array<uint32_t, 3>> triangles;
      if (!triangulate_face(lifted, ring, triangles))
        throw_input_error(source, part.line, "part '" + part.name + "': polygon cannot be split into convex pieces");
      for (const auto& t : triangles) pieces.push_back({{lifted[t[0]], lifted[t[1]], lifted[t[2]]}});
    }
    return pieces;
  }
  for (const TriangleMesh& mesh : part.placed_solids) {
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
