#include "blocking/two_step_moves.h"
#include "blocking/table_annotations.h"

#include "core/error.h"
#include "geometry/blocking_cone.h"
#include "geometry/convex_pieces.h"
#include "geometry/half_spaces.h"
#include "geometry/visibility.h"

#include <optional>
#include <stdexcept>

namespace apart {
namespace {

// The interior of M = A + (-B): B's translations that overlap obstacle A.
std::vector<HalfSpace> obstacle_planes(const ConvexPiece& obstacle, const ConvexPiece& moving) {
  std::vector<Vec3> differences;
  for (const Vec3& a : obstacle.vertices)
    for (const Vec3& b : moving.vertices) differences.push_back(a - b);
  return hull_half_spaces(convex_hull_mesh(differences));
}

// Where origin + t d first lies inside M for t >= 0 (and t < length for a segment), if it does.
std::optional<Rational> first_inside(const std::vector<HalfSpace>& planes, const Vec3& origin, const Vec3& d,
                                     const std::optional<Rational>& length) {
  LineInterval i = line_interval(planes, origin, d, true);
  if (i.empty || (i.hi && !(*i.hi > 0)) || (length && i.lo && !(*i.lo < *length))) return std::nullopt;
  return i.lo && *i.lo > 0 ? *i.lo : Rational(0);
}

// Per piece pair of `moving` against `obstacle`, the translations that overlap.
using Obstacles = std::vector<std::vector<HalfSpace>>;
Obstacles obstacles(const std::vector<ConvexPiece>& obstacle, const std::vector<ConvexPiece>& moving) {
  Obstacles out;
  for (const ConvexPiece& a : obstacle)
    for (const ConvexPiece& b : moving) out.push_back(obstacle_planes(a, b));
  return out;
}

// Whether moving by `first` (the segment), then along `then` to infinity, meets an obstacle.
bool path_meets(const Obstacles& obstacles, const Vec3& first, const Vec3& then) {
  for (const auto& planes : obstacles)
    if (first_inside(planes, Vec3{}, first, Rational(1)) || first_inside(planes, first, then, std::nullopt)) return true;
  return false;
}

}  // namespace

PartSet two_step_blockers(const Assembly& assembly, size_t part, const Vec3& first, const Vec3& then) {
  const std::vector<ConvexPiece> moving = convex_pieces(assembly.parts[part], 3, assembly.source);
  PartSet out(assembly.parts.size());
  for (size_t q = 0; q < assembly.parts.size(); ++q)
    if (q != part && path_meets(obstacles(convex_pieces(assembly.parts[q], 3, assembly.source), moving), first, then)) out.set(q);
  return out;
}

BlockingTable with_two_step_moves(const BlockingTable& table, const Assembly& assembly, TwoStepStats* stats) {
  if (table.continuous()) throw std::invalid_argument("two-step moves need a finite direction set (axes, cube, cad or a file)");
  if (assembly.dimension != 3) throw std::invalid_argument("two-step moves are computed for 3D assemblies only");
  const size_t n = table.part_count();
  std::vector<std::vector<ConvexPiece>> pieces;
  for (const Part& part : assembly.parts) pieces.push_back(convex_pieces(part, 3, assembly.source));
  std::vector<std::vector<Obstacles>> planes(n, std::vector<Obstacles>(n));  // [p moving][q obstacle]
  for (size_t p = 0; p < n; ++p)
    for (size_t q = 0; q < n; ++q)
      if (p != q) planes[p][q] = obstacles(pieces[q], pieces[p]);

  // Rule 1 is for visible parts (seen in some axis view); rule 4 for every part.
  const AxisVisibility visibility = axis_visibility(assembly);
  std::vector<DirectionCell> cells = table.cells();
  struct Move {
    size_t part;
    DirectionCell cell;
    PartSet blockers;
  };
  std::vector<Move> moves;
  TwoStepStats st;
  const size_t base_cells = table.cell_count();
  for (size_t p = 0; p < n; ++p) {
    if (assembly.parts[p].fixed) continue;
    for (size_t cu = 0; cu < base_cells; ++cu) {
      const Vec3 u = table.cells()[cu].representative;
      if (table.blockers(p, cu, Scope::global).none()) continue;  // one move will do
      // The positive obstruction value along u: the nearest entry into a part not touched at once.
      std::optional<Rational> reach;
      for (size_t q = 0; q < n; ++q) {
        if (q == p) continue;
        for (const auto& pl : planes[p][q])
          if (auto t = first_inside(pl, Vec3{}, u, std::nullopt); t && *t > 0 && (!reach || *t < *reach)) reach = *t;
      }
      if (!reach) continue;
      // Rule 1's displacement: the part's own size along u, when shorter.
      Rational low, high;
      bool first = true;
      for (const ConvexPiece& piece : pieces[p])
        for (const Vec3& v : piece.vertices) {
          Rational x = dot(v, u);
          if (first || x < low) low = x;
          if (first || x > high) high = x;
          first = false;
        }
      std::vector<Rational> lengths;
      Rational size = (high - low) / dot(u, u);  // in units of u
      if (size > 0 && size < *reach && !visibility.hidden(p)) lengths.push_back(size);  // rule 1 first: the shorter move
      lengths.push_back(*reach);
      for (const Rational& length : lengths)
        for (size_t cv = 0; cv < base_cells; ++cv) {
          const Vec3 v = table.cells()[cv].representative;
          if (primitive(v) == primitive(u) || primitive(v) == primitive(Vec3{} - u)) continue;
          ++st.candidates;
          const Vec3 shift = length * u;
          PartSet blockers(n);
          for (size_t q = 0; q < n; ++q)
            if (q != p && path_meets(planes[p][q], shift, v)) blockers.set(q);
          // Dominated when a single translation is blocked by a subset, or an earlier move is.
          bool dominated = false;
          for (size_t c = 0; c < base_cells && !dominated; ++c) {
            PartSet single = table.blockers(p, c, Scope::global);
            dominated = (single & ~blockers).none();
          }
          for (const Move& m : moves)
            if (m.part == p && (m.blockers & ~blockers).none()) dominated = true;
          if (dominated) continue;
          moves.push_back({p, DirectionCell{0, v, shift}, blockers});
        }
    }
  }
  for (const Move& m : moves) cells.push_back(m.cell);
  BlockingTable out(table.part_names(), cells, false);
  for (Scope s : {Scope::global, Scope::local})
    for (size_t c = 0; c < base_cells; ++c)
      for (size_t p = 0; p < n; ++p) {
        PartSet b = table.blockers(p, c, s);
        for (size_t q = b.find_first(); q != PartSet::npos; q = b.find_next(q)) out.add_blocker(p, c, s, q);
      }
  for (size_t k = 0; k < moves.size(); ++k) {
    const size_t c = base_cells + k;
    for (size_t p = 0; p < n; ++p)
      for (size_t q = 0; q < n; ++q) {
        if (q == p) continue;
        bool blocks = p == moves[k].part ? moves[k].blockers.test(q) : true;
        if (blocks)
          for (Scope s : {Scope::global, Scope::local}) out.add_blocker(p, c, s, q);
      }
  }
  apply_annotations(out, assembly);  // a threaded part is held by its screw in two moves too
  st.added = moves.size();
  if (stats) *stats = st;
  return out;
}

}  // namespace apart
