#include "terminal_report.h"

#include <unistd.h>

#include <chrono>
#include <iostream>
#include <memory>
#include <mutex>

namespace apart::cli {
namespace {

struct Terminal {
  std::mutex mutex;
  bool line_open = false;  // a progress line waits for its end
  std::chrono::steady_clock::time_point last{};
};

}  // namespace

Reporter terminal_reporter() {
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
      if (!last && now - terminal->last < std::chrono::milliseconds(100)) return;  // a redraw every 0.1 s at most
      terminal->last = now;
      std::cerr << "\r" << stage << ": " << done;
      if (total) std::cerr << "/" << total;
      std::cerr << std::flush;
      terminal->line_open = !last;
      if (last) std::cerr << "\n";
    };
  }
  return r;
}

}  // namespace apart::cli
