// Giri 2019's chromosome and fitness: a chromosome is a permutation of the part contact graph's
// edges; decoding cuts them in order. A cut that leaves its component connected does nothing; one
// that splits it separates a part (the other side a part or not) or two subassemblies, and is legal
// when one side can translate away from the other (exact, on the problem's blocking). Fitness is
// equations (1)-(6): TC1 = n a1, TC2 = the sum of me(x) over the cuts (-k1 for an illegal one,
// k1 = (n - s1) a2 for the cut at position s1), TC3 = -k1 per removal against the precedence
// database.
#pragma once

#include "planning/problem.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace apart {

using ContactEdge = std::pair<size_t, size_t>;  // (p_i, p_j), p_i < p_j

// The part contact graph of a problem, from its table: an edge where one part constrains the other
// locally (they touch; a fixed part's own row is ignored), in part order. A part with no such edge (a precedence file, or CAD contacts
// lost to clearance) is joined to the parts that block it or that it blocks anywhere.
std::vector<ContactEdge> contact_edges(const Problem& problem);

struct GiriWeights {
  double a1 = 20, a2 = 2;  // the paper's edge value and edge cut constants
};

// The fixed parts count as one node (the fixture): a cut never separates two of them.

// One cut that split a component: `moving` leaves `from` (the component before the cut) along
// `cell`; illegal cuts have no cell.
struct CutOperation {
  size_t position;  // s1, 1-based
  Mask moving, from;
  bool legal;
  size_t cell = 0;
};

struct DecodedChromosome {
  double tc1 = 0, tc2 = 0, tc3 = 0;
  double fitness() const { return tc1 + tc2 + tc3; }
  std::vector<CutOperation> operations;
  size_t violations = 0;
};

// With `repaired`, a cut that cannot be made yet (it would split illegally, or move a subassembly
// out of the main assembly where the problem allows none) waits until one can, and `repaired`
// receives the order the cuts were made in (ours: the paper decodes as given).
DecodedChromosome decode_chromosome(const Problem& problem, const std::vector<ContactEdge>& edges,
                                    const std::vector<size_t>& chromosome, const GiriWeights& weights,
                                    std::vector<size_t>* repaired = nullptr);

// The removals of the main assembly (the parts that have not left it) in order, as plan steps,
// until the problem's targets are gone; parts no edge reaches are taken last. None when an
// operation on the main assembly before that is illegal, or a subassembly would leave where the
// problem allows none. A subassembly that leaves is taken as the steps the other solvers search
// (Problem::split_into_choices: single parts and minimal subassemblies within it).
// With `complete` (ours, the GA's repair), the plan follows the operations up to the first that
// is illegal or moves a subassembly where none is allowed, and then takes the first removable
// part until the targets are gone: a plan whenever one exists.
std::optional<std::vector<StepChoice>> main_assembly_steps(const Problem& problem, const DecodedChromosome& decoded,
                                                           bool complete = false);

// A cell along which `moving` leaves the parts `among` (it among them), if any.
std::optional<size_t> separating_cell(const Problem& problem, const Mask& moving, const Mask& among);

// The operations in Table 2's form: "p2" (a part leaves), "p3,p4" (a two-part subassembly
// divided), "Sa{p1,p2} & Sa{p3,p4}" (a split into two subassemblies, the first the one that moved).
std::string operations_text(const Problem& problem, const DecodedChromosome& decoded);

}  // namespace apart
