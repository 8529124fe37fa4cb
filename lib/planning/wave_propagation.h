// Selective disassembly by disassembly wave propagation (Srinivasan & Gadh 2000): the removal
// influence graph of a problem, the beta wave from the boundary and a tau wave from each target
// (Definitions 1 and 2), intersection events and the sequence each determines (Definition 3),
// and the two event orders of section 3: MWP (every intersection, by time step) and PIE (the
// phi-1, phi-2 and phi-3 events of Definition 4 only). Where the paper is ambiguous, the choice
// made is stated at the place it is made (wave_propagation.cpp) and pinned by the golden tests of
// the paper's examples (tests/planning/wave_propagation_test.cpp).
#pragma once

#include "planning/problem.h"

#include <ostream>
#include <string>
#include <vector>

namespace apart {

// Section 2.2 over `components` (the parts present; fasteners are left out, section 4):
// Delta_i (i can leave now: a boundary component C_b) and RI_i^j (Delta_i is false and i can
// leave once j alone is gone). Fixed parts are components that never leave.
struct InfluenceGraph {
  Mask components;
  Mask boundary;
  std::vector<Mask> influence;  // [i]: the j with RI_i^j
};
InfluenceGraph influence_graph(const Problem& problem, Mask components);

// The waves. beta[i] = a when i is in beta_a (the fewest removals that free i one component at a
// time); 0: the beta wave never reaches i. tau[k][i] = a when i is in tau_a of target k; -1: never.
struct Waves {
  std::vector<size_t> targets;
  std::vector<int> beta;
  std::vector<std::vector<int>> tau;
  int last_tau_level = 0;  // the deepest tau level of any wave
};
Waves propagate_waves(const InfluenceGraph& graph, const std::vector<size_t>& targets);

// The sequence an intersection at `meeting` of the tau waves of `targets` (indices into
// waves.targets) with the beta wave determines: C_b ~> C_w, then C_w ~> C_x for each target in
// order, each part once. Empty when the beta wave does not reach `meeting`.
std::vector<size_t> event_sequence(const InfluenceGraph& graph, const Waves& waves, size_t meeting,
                                   const std::vector<size_t>& targets);

enum class WaveAlgorithm { mwp, pie };

struct WaveEvent {
  enum class Kind { disjoint, common, phi1, phi2, phi3 };  // disjoint/common: MWP's; phi: PIE's
  int time;
  Kind kind;
  size_t meeting;               // C_w
  std::vector<size_t> targets;  // C' as part indices, in target order
  std::vector<size_t> sequence;
};
std::string event_kind_name(WaveEvent::Kind kind);

struct WaveOptions {
  WaveAlgorithm algorithm = WaveAlgorithm::mwp;
  int max_time_step = 0;       // MWP's limiting time step T' (0: none)
  bool stop_at_bound = true;   // stop once S reaches the lower bound (see wave_propagation.cpp)
  size_t max_events = 0;       // 0: no limit
  double max_seconds = 0;      // 0: no limit; checked at each time step and every 1024 events
  std::ostream* trace = nullptr;
};

struct WaveResult {
  std::vector<size_t> sequence;      // best S found for all targets; empty: none
  std::vector<WaveEvent> events;     // every event evaluated, in order
  std::vector<std::vector<size_t>> best_by_time;  // S for C after each time step (empty: none yet)
  int time_steps = 0;                // the last time step processed
  std::string stopped_by;            // "waves ended", "lower bound", "time step limit", "event limit", "time limit"
};

WaveResult wave_search(const InfluenceGraph& graph, const Waves& waves, const std::vector<std::string>& names,
                       const WaveOptions& options);

}  // namespace apart
