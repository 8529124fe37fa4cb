// Which piece pairs of a part pair need their exact cone (issue 36). A piece pair's cone lies in
// the cone spanned by the difference of the pieces' bounding boxes (obstacle box minus moving
// box, itself a box): where that box is apart from the origin, the piece pair is separate and its
// cone is inside the positive hull of the box's 8 corners. So when a cone already computed for
// the part pair holds those corners in its closure, the piece pair's cone is masked by it
// (masked_cones would drop it: a separate cone inside another changes no blocking) and is never
// computed. Near piece pairs come first (box difference nearest the origin), since their wide
// cones mask the far ones; a tessellated plate's many pieces against a bolt through it are
// mostly far.
#pragma once

#include "geometry/blocking_cone.h"

#include <array>
#include <vector>

namespace apart {

struct PieceBox {
  Vec3 min, max;
  std::array<double, 3> low{}, high{};  // min and max rounded to the nearest doubles
};
PieceBox piece_box(const ConvexPiece& piece);

class PiecePairOrder {
 public:
  PiecePairOrder(const std::vector<PieceBox>& obstacle, const std::vector<PieceBox>& moving);
  // Piece pair indices (obstacle * moving count + moving), nearest box difference first.
  const std::vector<size_t>& order() const { return order_; }
  // A computed cone, ready to be asked: its exact normals and their unit directions.
  struct Masker {
    std::vector<Vec3> normals;
    std::vector<std::array<double, 3>> units, approx;  // unit directions; the normals as doubles
    std::vector<double> size;                            // per normal the sum of its |coordinates|
  };
  static Masker masker(const BlockingCone& cone);
  // Whether the piece pair's box difference is apart from the origin and its corners lie in the
  // closure of the cone (exact; floating point only to skip hopeless tests).
  bool masked_by(size_t pair, const Masker& cone) const;
  // The same over several cones, trying first the one that masked last (`hint`, updated).
  bool masked_by_any(size_t pair, const std::vector<Masker>& cones, size_t& hint) const;

 private:
  size_t moving_count_;
  std::vector<PieceBox> obstacle_, moving_;
  std::vector<size_t> order_;
  std::vector<std::array<double, 3>> centre_;  // per pair: the unit direction to its box's centre, for the caps
  std::vector<char> apart_;
};

}  // namespace apart
