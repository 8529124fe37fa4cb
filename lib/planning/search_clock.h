// Time and node budgets, time stamps for the statistics, and progress lines on stderr.
#pragma once

#include "planning/solver.h"

#include <chrono>
#include <iostream>

namespace apart {

class SearchClock {
 public:
  SearchClock(const SolveOptions& options, std::string solver)
      : options_(options), solver_(std::move(solver)), start_(std::chrono::steady_clock::now()), last_report_(start_) {}

  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

  // Checked every so many nodes: "time" or "nodes" when a budget is spent, else empty.
  std::string over_budget(size_t nodes) {
    if (options_.budget.nodes && nodes >= options_.budget.nodes) return "nodes";
    if ((nodes & 1023) == 0 && options_.budget.seconds > 0 && seconds() >= options_.budget.seconds) return "time";
    return "";
  }

  // A progress line every two seconds when asked for.
  void report(size_t nodes, double best) {
    if (!options_.progress || (nodes & 4095) != 0) return;
    auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::seconds(2)) return;
    last_report_ = now;
    std::cerr << solver_ << ": " << nodes << " nodes, " << seconds() << " s, best " << best << "\n";
  }

 private:
  const SolveOptions& options_;
  std::string solver_;
  std::chrono::steady_clock::time_point start_, last_report_;
};

}  // namespace apart
