#include "planning/edge_cut_decoder.h"

#include <bit>

namespace apart {
namespace {

// The parts joined to `start` by live edges (`neighbours[p]`: p's live neighbours); the fixed
// parts count as one (they are the fixture).
Mask component(size_t start, const std::vector<Mask>& neighbours, Mask fixed) {
  Mask reached = part_bit(start), frontier = reached;
  if (reached & fixed) reached |= fixed, frontier = reached;
  while (frontier) {
    Mask next = 0;
    for (size_t f : parts_of(frontier)) next |= neighbours[f];
    next &= ~reached;
    if ((next & fixed) && !(reached & fixed)) next |= fixed;
    reached |= next;
    frontier = next;
  }
  return reached;
}

}  // namespace

std::optional<size_t> separating_cell(const Problem& problem, Mask moving, Mask among) {
  for (size_t c = 0; c < problem.table().cell_count(); ++c)
    if (std::popcount(moving) == 1 ? problem.free_in(first_part(moving), c, among) : problem.set_free_in(moving, c, among)) return c;
  return std::nullopt;
}

std::vector<ContactEdge> contact_edges(const Problem& problem) {
  const BlockingTable& t = problem.table();
  const size_t n = problem.part_count();
  // A fixed part never moves, so only what it blocks counts (a precedence file gives it no rows).
  auto touches = [&](size_t i, size_t j, Scope scope) {
    const bool i_moves = !(problem.fixed() >> i & 1), j_moves = !(problem.fixed() >> j & 1);
    for (size_t c = 0; c < t.cell_count(); ++c)
      if (!t.cells()[c].two_step() &&  // single translations: a two-step cell is one part's own
          ((i_moves && t.blocks(j, i, c, scope)) || (j_moves && t.blocks(i, j, c, scope))))
        return true;
    return false;
  };
  std::vector<ContactEdge> edges;
  std::vector<bool> has_edge(n, false);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (touches(i, j, Scope::local)) edges.push_back({i, j}), has_edge[i] = has_edge[j] = true;
  for (size_t i = 0; i < n; ++i) {
    if (has_edge[i]) continue;
    for (size_t j = 0; j < n; ++j)
      if (j != i && touches(i, j, Scope::global)) {
        ContactEdge e{std::min(i, j), std::max(i, j)};
        if (std::find(edges.begin(), edges.end(), e) == edges.end()) edges.push_back(e);
      }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

DecodedChromosome decode_chromosome(const Problem& problem, const std::vector<ContactEdge>& edges,
                                    const std::vector<size_t>& chromosome, const GiriWeights& w) {
  DecodedChromosome d;
  const size_t n = edges.size();
  d.tc1 = static_cast<double>(n) * w.a1;
  std::vector<Mask> neighbours(problem.part_count(), 0);
  for (auto [a, b] : edges) neighbours[a] |= part_bit(b), neighbours[b] |= part_bit(a);
  Mask main = problem.all();  // the parts still in the assembly; a subassembly that leaves, leaves it
  for (size_t s = 0; s < chromosome.size(); ++s) {
    auto [pi, pj] = edges[chromosome[s]];
    neighbours[pi] &= ~part_bit(pj), neighbours[pj] &= ~part_bit(pi);
    Mask v1 = component(pi, neighbours, problem.fixed());
    if (v1 & part_bit(pj)) continue;  // equation (4), fourth case: still connected, nothing moves
    Mask v2 = component(pj, neighbours, problem.fixed());
    const Mask from = v1 | v2;
    const double k1 = static_cast<double>(n - (s + 1)) * w.a2;  // equation (5)
    // Which side leaves: the one without a fixed part; else the smaller (ties: the side without
    // the lower-numbered part). The paper's cases 1-3 ask that one side can move relative to the
    // other; we check it exactly for every case, the two-part split of case 1 included (the paper
    // gives it zero unchecked), among every part still in the assembly when the component is part
    // of it (the two coincide for a connected contact graph).
    Mask moving = v1, stays = v2;
    bool fixed1 = (v1 & problem.fixed()) != 0, fixed2 = (v2 & problem.fixed()) != 0;
    if (fixed1 && !fixed2) std::swap(moving, stays);
    else if (fixed1 == fixed2 && (std::popcount(v2) < std::popcount(v1) ||
                                  (std::popcount(v2) == std::popcount(v1) && first_part(v2) > first_part(v1))))
      std::swap(moving, stays);
    const Mask among = (from & ~main) == 0 ? main : from;
    std::optional<size_t> cell;
    if (!(fixed1 && fixed2)) {
      cell = separating_cell(problem, moving, among);
      if (!cell && !((moving == v1 ? fixed2 : fixed1))) {  // the other side may leave instead
        if ((cell = separating_cell(problem, stays, among))) std::swap(moving, stays);
      }
    }
    CutOperation op{s + 1, moving, from, cell.has_value(), cell.value_or(0)};
    if (!op.legal) d.tc2 -= k1, ++d.violations;
    // TC3, equation (6): the precedence database of rules 1-4 would add -k1 here for a removal
    // before its precedence parts; the blocking table already holds every geometric precedence
    // (and threaded annotations), and the rules' own database is not built yet, so TC3 stays 0.
    if ((from & ~main) == 0 && op.legal) main &= ~moving;
    d.operations.push_back(op);
  }
  return d;
}

std::optional<std::vector<StepChoice>> main_assembly_steps(const Problem& problem, const DecodedChromosome& d) {
  std::vector<StepChoice> steps;
  Mask main = problem.all();
  for (const CutOperation& op : d.operations) {
    if (problem.done(main)) break;
    if ((op.from & ~main) != 0) continue;  // inside a subassembly that has left
    if (!op.legal) return std::nullopt;
    if (std::popcount(op.moving) > 1 && !problem.subassemblies()) return std::nullopt;
    steps.push_back({first_part(op.moving), op.cell, std::popcount(op.moving) > 1 ? op.moving : 0});
    main &= ~op.moving;
  }
  // Parts no edge reaches are free of every other: take them last.
  for (size_t p : parts_of(main & ~problem.fixed())) {
    if (problem.done(main)) break;
    auto cell = problem.first_free_cell(p, main);
    if (!cell) return std::nullopt;
    steps.push_back({p, *cell, 0});
    main &= ~part_bit(p);
  }
  if (!problem.done(main)) return std::nullopt;
  return steps;
}

std::string operations_text(const Problem& problem, const DecodedChromosome& d) {
  auto set_text = [&](Mask m) {
    std::string out;
    for (size_t p : parts_of(m)) out += (out.empty() ? "" : ",") + problem.part_names()[p];
    return out;
  };
  std::string out;
  for (const CutOperation& op : d.operations) {
    Mask rest = op.from & ~op.moving;
    const int m = std::popcount(op.moving), r = std::popcount(rest);
    std::string text = m == 1 && r == 1 && !(rest & problem.fixed()) ? set_text(op.from)  // a two-part subassembly divided
                       : m == 1         ? set_text(op.moving)                     // a part removed
                       : r == 1         ? "Sa{" + set_text(op.moving) + "} & " + set_text(rest)
                                        : "Sa{" + set_text(op.moving) + "} & Sa{" + set_text(rest) + "}";
    out += (out.empty() ? "" : " -> ") + text + (op.legal ? "" : " (illegal)");
  }
  return out;
}

}  // namespace apart
