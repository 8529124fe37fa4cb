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

  // time_limit or node_limit when a budget is spent, else finished. The clock is read at most once
  // per `stride` nodes counted (searches whose counts jump, as a beam's or a GA's generations, are
  // read as soon as they pass the next mark), and sooner where nodes are costly: the gap between
  // reads halves while one took over 10 ms (bnb with spanning-tree bounds on 300 parts overshot a
  // 10 s budget by 6 s at a fixed 1024) and doubles back while they take under 1 ms.
  StopReason over_budget(size_t nodes, size_t stride = 1024) {
    if (options_.cancel && options_.cancel->load(std::memory_order_relaxed)) return StopReason::time_limit;
    if (options_.budget.nodes && nodes >= options_.budget.nodes) return StopReason::node_limit;
    if (options_.budget.seconds > 0 && nodes >= next_time_check_) {
      const double now = seconds();
      if (now - last_check_ > 0.01) gap_ = std::max<size_t>(1, gap_ / 2);
      else if (now - last_check_ < 0.001) gap_ = std::min(stride, gap_ * 2);
      last_check_ = now;
      next_time_check_ = nodes + std::min(gap_, stride);
      if (now >= options_.budget.seconds) return StopReason::time_limit;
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
  size_t next_time_check_ = 0, gap_ = 1;
  double last_check_ = 0;
};

}  // namespace apart
