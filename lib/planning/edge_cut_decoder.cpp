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
    Mask next;
    for (size_t f : parts_of(frontier)) next |= neighbours[f];
    next -= reached;
    if ((next & fixed) && !(reached & fixed)) next |= fixed;
    reached |= next;
    frontier = next;
  }
  return reached;
}

}  // namespace

std::optional<size_t> separating_cell(const Problem& problem, const Mask& moving, const Mask& among) {
  for (size_t c = 0; c < problem.table().cell_count(); ++c)
    if (moving.count() == 1 ? problem.free_in(first_part(moving), c, among) : problem.set_free_in(moving, c, among)) return c;
  return std::nullopt;
}

std::vector<ContactEdge> contact_edges(const Problem& problem) {
  const BlockingTable& t = problem.table();
  const size_t n = problem.part_count();
  // A fixed part never moves, so only what it blocks counts (a precedence file gives it no rows).
  auto touches = [&](size_t i, size_t j, Scope scope) {
    const bool i_moves = !(problem.fixed().has(i)), j_moves = !(problem.fixed().has(j));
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
                                    const std::vector<size_t>& chromosome, const GiriWeights& w, std::vector<size_t>* repaired) {
  DecodedChromosome d;
  const size_t n = edges.size();
  d.tc1 = static_cast<double>(n) * w.a1;
  std::vector<Mask> neighbours(problem.part_count());
  for (auto [a, b] : edges) neighbours[a] |= part_bit(b), neighbours[b] |= part_bit(a);
  Mask main = problem.all();  // the parts still in the assembly; a subassembly that leaves, leaves it
  size_t position = 0;        // genes cut so far
  // Cuts gene `e` at the next position. In repair mode a cut that would split illegally (or take a
  // subassembly out of the main assembly where the problem allows none) is not made: the edge
  // stays, and false comes back.
  auto cut = [&](size_t e, bool may_defer) {
    auto [pi, pj] = edges[e];
    neighbours[pi] -= part_bit(pj), neighbours[pj] -= part_bit(pi);
    Mask v1 = component(pi, neighbours, problem.fixed());
    if (v1 & part_bit(pj)) {  // equation (4), fourth case: still connected, nothing moves
      ++position;
      return true;
    }
    Mask v2 = component(pj, neighbours, problem.fixed());
    const Mask from = v1 | v2;
    // Which side leaves: the one without a fixed part; else the smaller (ties: the side without
    // the lower-numbered part). The paper's cases 1-3 ask that one side can move relative to the
    // other; we check it exactly for every case, the two-part split of case 1 included (the paper
    // gives it zero unchecked), among every part still in the assembly when the component is part
    // of it (the two coincide for a connected contact graph).
    Mask moving = v1, stays = v2;
    bool fixed1 = v1.intersects(problem.fixed()), fixed2 = v2.intersects(problem.fixed());
    if (fixed1 && !fixed2) std::swap(moving, stays);
    else if (fixed1 == fixed2 && (v2.count() < v1.count() ||
                                  (v2.count() == v1.count() && first_part(v2) > first_part(v1))))
      std::swap(moving, stays);
    const bool in_main = from.subset_of(main);
    const Mask among = in_main ? main : from;
    std::optional<size_t> cell;
    if (!(fixed1 && fixed2)) {
      cell = separating_cell(problem, moving, among);
      if (!cell && !((moving == v1 ? fixed2 : fixed1))) {  // the other side may leave instead
        if ((cell = separating_cell(problem, stays, among))) std::swap(moving, stays);
      }
    }
    const bool usable = cell && (!in_main || moving.count() == 1 || problem.subassemblies());
    if (may_defer && !usable) {
      neighbours[pi] |= part_bit(pj), neighbours[pj] |= part_bit(pi);
      return false;
    }
    const double k1 = static_cast<double>(n - (position + 1)) * w.a2;  // equation (5)
    CutOperation op{position + 1, moving, from, cell.has_value(), cell.value_or(0)};
    ++position;
    if (!op.legal) d.tc2 -= k1, ++d.violations;
    // TC3, equation (6): the precedence database of rules 1-4 would add -k1 here for a removal
    // before its precedence parts; the blocking table already holds every geometric precedence
    // (and threaded annotations), and the rules' own database is not built yet, so TC3 stays 0.
    if (in_main && op.legal) main -= moving;
    d.operations.push_back(op);
    return true;
  };
  if (!repaired) {
    for (size_t e : chromosome) cut(e, false);
    return d;
  }
  // Repair (ours, beyond the paper): a cut that cannot be made yet waits, and the waiting ones
  // are tried again, in chromosome order, after every cut that splits; what never becomes
  // possible is cut last, as the paper would. The order the cuts were made in is the repaired
  // chromosome.
  repaired->clear();
  std::vector<size_t> waiting;
  auto retry_waiting = [&] {
    for (bool progress = true; progress && !waiting.empty();) {
      progress = false;
      for (size_t k = 0; k < waiting.size(); ++k) {
        const size_t operations = d.operations.size();
        if (!cut(waiting[k], true)) continue;
        repaired->push_back(waiting[k]);
        waiting.erase(waiting.begin() + static_cast<long>(k));
        if (d.operations.size() > operations) {  // a split: earlier waiting cuts may work now
          progress = true;
          break;
        }
        --k;
      }
    }
  };
  for (size_t e : chromosome) {
    const size_t operations = d.operations.size();
    if (!cut(e, true)) {
      waiting.push_back(e);
      continue;
    }
    repaired->push_back(e);
    if (d.operations.size() > operations) retry_waiting();
  }
  for (size_t e : waiting) cut(e, false), repaired->push_back(e);
  return d;
}

std::optional<std::vector<StepChoice>> main_assembly_steps(const Problem& problem, const DecodedChromosome& d, bool complete) {
  std::vector<StepChoice> steps;
  Mask main = problem.all();
  for (const CutOperation& op : d.operations) {
    if (problem.done(main)) break;
    if (!op.from.subset_of(main)) continue;  // inside a subassembly that has left
    if (!op.legal || (op.moving.count() > 1 && !problem.subassemblies())) {
      if (complete) break;
      return std::nullopt;
    }
    if (op.moving.count() == 1) {
      steps.push_back({first_part(op.moving), op.cell, Mask()});
    } else {
      // The cut may move any set that leaves; the plan takes it as the steps the other solvers
      // search (single parts and minimal subassemblies), so no plan counts a larger set as one.
      auto split = problem.split_into_choices(op.moving, op.cell, main);
      if (!split) {
        if (complete) break;
        return std::nullopt;
      }
      steps.insert(steps.end(), split->begin(), split->end());
    }
    main -= op.moving;
  }
  if (complete) {
    // Removal only frees parts: taking the first removable part until none is left ends with the
    // targets gone exactly when any plan from here does.
    while (!problem.done(main)) {
      std::vector<StepChoice> options = problem.choices(main);
      std::erase_if(options, [](const StepChoice& c) { return !c.moving.empty(); });
      if (options.empty()) return std::nullopt;
      steps.push_back(options.front());
      main -= part_bit(options.front().part);
    }
    return steps;
  }
  // Parts no edge reaches are free of every other: take them last.
  for (size_t p : parts_of(main - problem.fixed())) {
    if (problem.done(main)) break;
    auto cell = problem.first_free_cell(p, main);
    if (!cell) return std::nullopt;
    steps.push_back({p, *cell, {}});
    main -= part_bit(p);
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
    Mask rest = op.from - op.moving;
    const int m = op.moving.count(), r = rest.count();
    std::string text = m == 1 && r == 1 && !(rest & problem.fixed()) ? set_text(op.from)  // a two-part subassembly divided
                       : m == 1         ? set_text(op.moving)                     // a part removed
                       : r == 1         ? "Sa{" + set_text(op.moving) + "} & " + set_text(rest)
                                        : "Sa{" + set_text(op.moving) + "} & Sa{" + set_text(rest) + "}";
    out += (out.empty() ? "" : " -> ") + text + (op.legal ? "" : " (illegal)");
  }
  return out;
}

}  // namespace apart
