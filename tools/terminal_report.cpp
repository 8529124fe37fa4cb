#include "terminal_report.h"

#include <unistd.h>

#include "core/progress_estimate.h"

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>

namespace apart::cli {
namespace {

bool quiet_output = false;

struct Terminal {
  std::mutex mutex;
  bool line_open = false;  // a progress line waits for its end
  std::chrono::steady_clock::time_point last{};
  std::set<std::string> finished;  // stages already given their line (not a terminal)
  std::map<std::string, ProgressEstimate> estimates;  // per stage, from its own rate
  // ", about 3 min left" for a line of a stage under way, or nothing.
  std::string left(const std::string& stage, size_t done, size_t total, std::chrono::steady_clock::time_point now) {
    const double t = std::chrono::duration<double>(now.time_since_epoch()).count();
    const std::optional<double> seconds = estimates[stage].remaining(t, done, total);
    return seconds ? " (" + ProgressEstimate::text(*seconds) + ")" : std::string();
  }
};

}  // namespace

void set_quiet(bool quiet) { quiet_output = quiet; }

Reporter terminal_reporter() {
  if (quiet_output) return {};
  auto terminal = std::make_shared<Terminal>();
  Reporter r;
  r.on_message = [terminal](const std::string& stage, const std::string& text) {
    std::lock_guard lock(terminal->mutex);
    if (terminal->line_open) std::cerr << "\n", terminal->line_open = false;
    std::cerr << stage << ": " << text << "\n";
  };
  if (isatty(2)) {
    r.on_progress = [terminal](const std::string& stage, size_t done, size_t total) {
      std::lock_guard lock(terminal->mutex);
      auto now = std::chrono::steady_clock::now();
      const bool last = total > 0 && done >= total;
      const std::string left = last ? std::string() : terminal->left(stage, done, total, now);  // every report feeds the rate
      if (!last && now - terminal->last < std::chrono::milliseconds(100)) return;  // a redraw every 0.1 s at most
      terminal->last = now;
      std::cerr << "\r\033[K" << stage << ": " << done;  // \033[K: clear what a longer line left
      if (total) std::cerr << "/" << total;
      std::cerr << left << std::flush;
      terminal->line_open = !last;
      if (last) std::cerr << "\n";
    };
  } else {
    // A log gets a stage's line when it ends, and a line every 10 s while a long one runs.
    terminal->last = std::chrono::steady_clock::now();
    r.on_progress = [terminal](const std::string& stage, size_t done, size_t total) {
      std::lock_guard lock(terminal->mutex);
      const auto now = std::chrono::steady_clock::now();
      if (total == 0 || done < total) {
        const std::string left = terminal->left(stage, done, total, now);
        if (now - terminal->last < std::chrono::seconds(10)) return;
        terminal->last = now;
        std::cerr << stage << ": " << done << (total ? "/" + std::to_string(total) : std::string()) << left << "\n";
        return;
      }
      if (!terminal->finished.insert(stage).second) return;
      terminal->last = now;
      std::cerr << stage << ": " << done << "/" << total << " done\n";
    };
  }
  return r;
}

}  // namespace apart::cli
