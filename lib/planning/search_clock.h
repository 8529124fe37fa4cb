// Time and node budgets, time stamps for the statistics, and progress messages.
#pragma once

#include "planning/solver.h"

#include <chrono>
#include <sstream>

namespace apart {

class SearchClock {
 public:
  SearchClock(const SolveOptions& options, std::string solver)
      : options_(options), solver_(std::move(solver)), start_(std::chrono::steady_clock::now()), last_report_(start_) {}

  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  // time_limit or node_limit when a budget is spent, else finished. The clock is read once per
  // `stride` nodes counted (searches whose counts jump, as a beam's or a GA's generations, are
  // read as soon as they pass the next mark): a solver whose nodes are costly passes 1.
  StopReason over_budget(size_t nodes, size_t stride = 1024) {
    if (options_.budget.nodes && nodes >= options_.budget.nodes) return StopReason::node_limit;
    if (options_.budget.seconds > 0 && nodes >= next_time_check_) {
      next_time_check_ = nodes + stride;
      if (seconds() >= options_.budget.seconds) return StopReason::time_limit;
    }
    return StopReason::finished;
  }

  // A progress message every two seconds when someone listens.
  void report(size_t nodes, double best) {
    if (!options_.report.on_message || (nodes & 4095) != 0) return;
    auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::seconds(2)) return;
    last_report_ = now;
    std::ostringstream line;
    line << nodes << " nodes, " << seconds() << " s, best " << best;
    options_.report.message(solver_, line.str());
  }

 private:
  const SolveOptions& options_;
  std::string solver_;
  std::chrono::steady_clock::time_point start_, last_report_;
  size_t next_time_check_ = 0;
};

}  // namespace apart
