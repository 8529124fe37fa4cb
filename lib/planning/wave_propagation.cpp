#include "planning/wave_propagation.h"

#include "precedence/graphs.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace apart {
namespace {

std::string names_text(const std::vector<size_t>& parts, const std::vector<std::string>& names) {
  std::string out = "{";
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + names[parts[i]];
  return out + "}";
}

// C_b ~> C_w along the beta wave. Where several components of the previous wave free C_w, the
// paper does not say which path it takes; we take the highest-numbered one, which gives Fig. 7's
// first row ({C7, C6, C5} for C5 rather than the equally short {C1, C4, C5}).
std::vector<size_t> beta_path(const InfluenceGraph& g, const Waves& w, size_t meeting) {
  if (w.beta[meeting] == 0) return {};
  std::vector<size_t> chain = {meeting};
  while (w.beta[chain.back()] > 1) {
    size_t cur = chain.back();
    std::optional<size_t> parent;
    for (size_t j : parts_of(g.influence[cur]))
      if (w.beta[j] == w.beta[cur] - 1) parent = j;
    chain.push_back(*parent);
  }
  std::reverse(chain.begin(), chain.end());
  return chain;
}

// C_w ~> C_x along target k's tau wave, C_w excluded: the components freed in turn, ending at
// the target (ties: the lowest-numbered).
std::vector<size_t> tau_path(const InfluenceGraph& g, const Waves& w, size_t k, size_t meeting) {
  std::vector<size_t> out;
  const std::vector<int>& level = w.tau[k];
  for (size_t cur = meeting; cur != w.targets[k];) {
    size_t parent = 0;
    for (size_t i = 0; i < level.size(); ++i)
      if (level[i] == level[cur] - 1 && !(g.boundary & part_bit(i)) && (g.influence[i] & part_bit(cur))) {
        parent = i;
        break;
      }
    out.push_back(parent);
    cur = parent;
  }
  return out;
}

}  // namespace

InfluenceGraph influence_graph(const Problem& problem, Mask components) {
  const size_t n = problem.part_count();
  auto to_set = [n](Mask m) {
    PartSet set(n);
    for (size_t p : parts_of(m)) set.set(p);
    return set;
  };
  // Section 2.2's attributes from the precedence stage, with every component a candidate for
  // RI, not only the mating adjacents: with global blocking a part can be held by one it does not
  // touch (the paper's section 4.2 extension to collision checking). Fixed parts never leave.
  const Mask movable = components - problem.fixed();
  SrinivasanAttributes a = srinivasan_attributes(problem.table(), to_set(components), problem.scope(),
                                                 std::vector<PartSet>(n, to_set(movable)));
  InfluenceGraph g;
  g.components = components;
  g.influence.assign(n, Mask());
  for (size_t i : parts_of(movable)) {
    if (a.disassemblable[i]) {
      g.boundary |= part_bit(i);
      continue;
    }
    const PartSet& ri = a.removal_influence[i];
    for (size_t j = ri.find_first(); j != PartSet::npos; j = ri.find_next(j))
      if (movable & part_bit(j)) g.influence[i] |= part_bit(j);
  }
  return g;
}

Waves propagate_waves(const InfluenceGraph& g, const std::vector<size_t>& targets) {
  Waves w;
  w.targets = targets;
  const size_t n = g.influence.size();
  w.beta.assign(n, 0);
  // Definition 2 (its "C_i in beta_0 u ... u beta_(a-1)" must mean "not in": a component joins
  // the wave once, at its first level).
  Mask front = g.boundary;
  for (size_t i : parts_of(front)) w.beta[i] = 1;
  for (int a = 2; front; ++a) {
    Mask next;
    for (size_t i : parts_of(g.components))
      if (w.beta[i] == 0 && (g.influence[i] & front)) next |= part_bit(i);
    for (size_t i : parts_of(next)) w.beta[i] = a;
    front = next;
  }
  // Definition 1: from a component that cannot leave to each component whose removal frees it.
  for (size_t x : targets) {
    std::vector<int> level(n, -1);
    level[x] = 0;
    std::vector<size_t> wave = {x};
    for (int a = 1; !wave.empty(); ++a) {
      std::vector<size_t> next;
      for (size_t i : wave) {
        if (g.boundary & part_bit(i)) continue;
        for (size_t j : parts_of(g.influence[i]))
          if (level[j] < 0) level[j] = a, next.push_back(j);
      }
      std::sort(next.begin(), next.end());
      if (!next.empty()) w.last_tau_level = std::max(w.last_tau_level, a);
      wave = next;
    }
    w.tau.push_back(level);
  }
  return w;
}

std::vector<size_t> event_sequence(const InfluenceGraph& g, const Waves& w, size_t meeting, const std::vector<size_t>& targets) {
  std::vector<size_t> seq = beta_path(g, w, meeting);
  if (seq.empty()) return seq;
  Mask in;
  for (size_t p : seq) in |= part_bit(p);
  for (size_t k : targets)
    for (size_t p : tau_path(g, w, k, meeting))
      if (!(in & part_bit(p))) in |= part_bit(p), seq.push_back(p);
  return seq;
}

std::string event_kind_name(WaveEvent::Kind kind) {
  switch (kind) {
    case WaveEvent::Kind::disjoint: return "disjoint";
    case WaveEvent::Kind::common: return "common";
    case WaveEvent::Kind::phi1: return "phi1";
    case WaveEvent::Kind::phi2: return "phi2";
    case WaveEvent::Kind::phi3: return "phi3";
  }
  return "?";
}

namespace {

// S for all targets from the events' sequences. The paper compares whole sequences for C
// (Fig. 7's last column; Fig. 12's OS joins four events); it does not say how events for parts
// of C are joined. We take the shortest union over every split of C into subsets that events
// cover (dynamic programming over subsets, up to 12 targets; beyond, greedily by fewest new
// components per target), groups in order of their first target, each component once.
class Combiner {
 public:
  explicit Combiner(size_t targets) : targets_(targets) {}

  void add(Mask subset, const std::vector<size_t>& seq) {
    auto it = best_.find(subset);
    if (it == best_.end() || seq.size() < it->second.size()) best_[subset] = seq;  // ties: the earliest
  }

  std::vector<size_t> best() {
    memo_.clear();
    auto r = targets_ <= 12 ? cover((uint64_t(1) << targets_) - 1) : greedy(Mask::first_n(targets_));
    return r ? r->second : std::vector<size_t>{};
  }

 private:
  using Cover = std::optional<std::pair<Mask, std::vector<size_t>>>;  // parts used, sequence

  static Cover join(const std::vector<size_t>& first, const Cover& rest) {
    std::pair<Mask, std::vector<size_t>> out{Mask(), first};
    for (size_t p : first) out.first |= part_bit(p);
    for (size_t p : rest->second)
      if (!(out.first & part_bit(p))) out.first |= part_bit(p), out.second.push_back(p);
    return out;
  }

  // Over at most 12 targets, so their subsets fit a machine word and enumerate as numbers.
  Cover cover(uint64_t u) {
    if (!u) return std::pair<Mask, std::vector<size_t>>{Mask(), {}};
    if (auto it = memo_.find(u); it != memo_.end()) return it->second;
    uint64_t low = u & (~u + 1);
    Cover best;
    for (uint64_t e = u; e; e = (e - 1) & u) {
      if (!(e & low)) continue;
      auto ev = best_.find(Mask::from_word(e));
      if (ev == best_.end()) continue;
      Cover rest = cover(u & ~e);
      if (!rest) continue;
      Cover c = join(ev->second, rest);
      if (!best || c->second.size() < best->second.size()) best = c;
    }
    memo_[u] = best;
    return best;
  }

  Cover greedy(Mask u) {
    std::pair<Mask, std::vector<size_t>> out{Mask(), {}};
    while (u) {
      const std::pair<const Mask, std::vector<size_t>>* pick = nullptr;
      double pick_ratio = 0;
      for (const auto& entry : best_) {
        if (!entry.first.subset_of(u)) continue;
        size_t fresh = 0;
        for (size_t p : entry.second) fresh += !(out.first & part_bit(p));
        double ratio = double(fresh) / entry.first.count();
        if (!pick || ratio < pick_ratio) pick = &entry, pick_ratio = ratio;
      }
      if (!pick) return std::nullopt;
      out = *join(out.second, std::pair<Mask, std::vector<size_t>>{Mask(), pick->second});
      u -= pick->first;
    }
    return out;
  }

  size_t targets_;
  std::map<Mask, std::vector<size_t>> best_;
  std::map<uint64_t, Cover> memo_;
};

}  // namespace

WaveResult wave_search(const InfluenceGraph& g, const Waves& w, const std::vector<std::string>& names, const WaveOptions& options) {
  WaveResult result;
  const size_t s = w.targets.size();
  std::ostream* trace = options.trace;
  const bool pie = options.algorithm == WaveAlgorithm::pie;
  Combiner combiner(s);

  if (trace) {
    *trace << "waves over " << g.components.count() << " components, targets " << names_text(w.targets, names) << "\n";
    int top = *std::max_element(w.beta.begin(), w.beta.end());
    *trace << "beta:";
    for (int a = 1; a <= top; ++a) {
      std::vector<size_t> level;
      for (size_t i = 0; i < w.beta.size(); ++i)
        if (w.beta[i] == a) level.push_back(i);
      *trace << "  " << a << ": " << names_text(level, names);
    }
    *trace << "\n";
    for (size_t k = 0; k < s; ++k) {
      *trace << "tau " << names[w.targets[k]] << ":";
      for (int a = 0; a <= w.last_tau_level; ++a) {
        std::vector<size_t> level;
        for (size_t i = 0; i < w.tau[k].size(); ++i)
          if (w.tau[k][i] == a) level.push_back(i);
        if (!level.empty()) *trace << "  " << a << ": " << names_text(level, names);
      }
      *trace << "\n";
    }
  }

  auto evaluate = [&](int time, WaveEvent::Kind kind, size_t meeting, const std::vector<size_t>& ks) {
    WaveEvent e{time, kind, meeting, {}, event_sequence(g, w, meeting, ks)};
    Mask subset;
    for (size_t k : ks) e.targets.push_back(w.targets[k]), subset |= part_bit(k);
    combiner.add(subset, e.sequence);
    if (trace)
      *trace << "T=" << time << "  event " << result.events.size() + 1 << "  " << event_kind_name(kind) << "  "
             << names_text(e.targets, names) << " at " << names[meeting] << "  S = " << names_text(e.sequence, names) << " ("
             << e.sequence.size() << ")\n";
    result.events.push_back(std::move(e));
  };
  const auto started = std::chrono::steady_clock::now();
  auto out_of_time = [&] {
    return options.max_seconds > 0 &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() >= options.max_seconds;
  };
  bool timed_out = false;
  auto out_of_events = [&] {
    if (!timed_out && (result.events.size() & 1023) == 1023) timed_out = out_of_time();
    return timed_out || (options.max_events && result.events.size() >= options.max_events);
  };

  // T = 0: the disjoint sequence of every target the beta wave reaches (PIE's phi-1 events).
  for (size_t k = 0; k < s; ++k)
    if (w.beta[w.targets[k]] > 0) evaluate(0, pie ? WaveEvent::Kind::phi1 : WaveEvent::Kind::disjoint, w.targets[k], {k});
  std::vector<size_t> best = combiner.best();
  result.best_by_time.push_back(best);
  if (trace) *trace << "T=0  S for C = " << (best.empty() ? "none" : names_text(best, names) + " (" + std::to_string(best.size()) + ")") << "\n";

  // A lower bound on n_S: every target, and a first removal that is not a target when no target
  // can leave at once. Beyond the paper: the search stops once S meets it, checked after each
  // propagation step (T >= 1); nothing later can be shorter. This is what makes Fig. 14's counts
  // for the wheel support (13 and 7) come out: its waves keep growing after T = 1, where S = 4
  // already meets the bound; run to the end, the counts are 19 and 15.
  bool target_free = false;
  for (size_t x : w.targets) target_free |= g.boundary.has(x);
  const size_t bound = s + (target_free ? 0 : 1);

  std::set<std::tuple<size_t, int, Mask>> pie_seen;  // (C_w, kind, C'): each phi event once
  for (int T = 1;; ++T) {
    if (T > w.last_tau_level) {
      result.stopped_by = "waves ended";
      break;
    }
    if (options.max_time_step && T > options.max_time_step) {
      result.stopped_by = "time step limit";
      break;
    }
    if (!timed_out) timed_out = out_of_time();
    if (out_of_events()) {
      result.stopped_by = timed_out ? "time limit" : "event limit";
      break;
    }
    result.time_steps = T;
    // Psi' (Definition 4), per wave: tau^x has not met beta^1 = beta_1 u ... u beta_T yet, or its
    // front tau^x_T meets beta_T.
    std::vector<bool> prime(s);
    for (size_t k = 0; k < s && pie; ++k) {
      bool met = false, front = false;
      for (size_t i = 0; i < w.beta.size(); ++i) {
        int t = w.tau[k][i], b = w.beta[i];
        if (t < 0 || b == 0 || t > T) continue;
        met |= b <= T;
        front |= t == T && b == T;
      }
      prime[k] = !met || front;
    }
    for (size_t c = 0; c < w.beta.size() && !out_of_events() && result.stopped_by.empty(); ++c) {
      if (w.beta[c] == 0) continue;
      std::vector<size_t> psi;  // the waves that have reached c by T
      for (size_t k = 0; k < s; ++k)
        if (w.tau[k][c] >= 0 && w.tau[k][c] <= T) psi.push_back(k);
      if (psi.size() < 2) continue;
      if (!pie) {
        // MWP: every combination of two or more of these waves, each once: at the first time
        // step all its waves have reached c (Fig. 7 counts the event at C4 only at T = 1).
        const size_t m = psi.size();
        if (m > 24) {  // 2^m combinations at one component: beyond any budget
          result.stopped_by = "event limit";
          break;
        }
        for (uint64_t sub = 1; sub < uint64_t(1) << m && !out_of_events(); ++sub) {  // m <= 24
          if (std::popcount(sub) < 2) continue;
          std::vector<size_t> ks;
          bool fresh = false;
          for (size_t q : parts_of(Mask::from_word(sub))) ks.push_back(psi[q]), fresh |= w.tau[psi[q]][c] == T;
          if (fresh) evaluate(T, WaveEvent::Kind::common, c, ks);
        }
        continue;
      }
      std::vector<size_t> psi_prime;
      for (size_t k : psi)
        if (prime[k]) psi_prime.push_back(k);
      auto subset_of = [](const std::vector<size_t>& ks) {
        Mask m;
        for (size_t k : ks) m |= part_bit(k);
        return m;
      };
      const int mu = static_cast<int>(psi.size()), nu = static_cast<int>(psi_prime.size());
      bool phi2 = nu >= 2 && w.beta[c] <= nu * T;
      if (phi2 && pie_seen.insert({c, 2, subset_of(psi_prime)}).second) evaluate(T, WaveEvent::Kind::phi2, c, psi_prime);
      // phi-3: all of Psi, when that is not the phi-2 event itself, and the route through C_w
      // takes fewer waves than the targets' own routes to the boundary. "Fewer" is strict, and
      // an event recurs at later time steps only as the other kind (the readings under which
      // Fig. 14's PIE counts for Figs. 1, 3, 8 and 10 all come out).
      if (mu >= 2 && w.beta[c] <= mu * T && !(phi2 && nu == mu)) {
        long through = w.beta[c], own = 0;
        bool reachable = true;
        for (size_t k : psi) {
          through += w.tau[k][c];
          reachable &= w.beta[w.targets[k]] > 0;
          own += w.beta[w.targets[k]];
        }
        if ((!reachable || through < own) && pie_seen.insert({c, 3, subset_of(psi)}).second)
          evaluate(T, WaveEvent::Kind::phi3, c, psi);
      }
    }
    std::vector<size_t> candidate = combiner.best();
    if (!candidate.empty() && (best.empty() || candidate.size() < best.size())) best = candidate;  // only when better
    result.best_by_time.push_back(best);
    if (trace) *trace << "T=" << T << "  S for C = " << (best.empty() ? "none" : names_text(best, names) + " (" + std::to_string(best.size()) + ")") << "\n";
    if (result.stopped_by.empty() && out_of_events()) result.stopped_by = timed_out ? "time limit" : "event limit";
    if (!result.stopped_by.empty()) break;
    if (options.stop_at_bound && !best.empty() && best.size() <= bound) {
      result.stopped_by = "lower bound";
      break;
    }
  }
  result.sequence = best;
  if (trace) *trace << "stopped: " << result.stopped_by << " after T=" << result.time_steps << ", " << result.events.size() << " events\n";
  return result;
}

}  // namespace apart
