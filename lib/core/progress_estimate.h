// How long a stage still needs, from its own rate so far: what the progress line of a long run
// says beside "done/total" (issue 36: continuous cells on tessellated CAD ran minutes with no
// word of how many more). Measured from the stage's first report, so a stage that starts after a
// long one is not charged for it; no estimate before two seconds of it, without progress, or with
// an unknown total. The front end keeps one per stage and prints it; the library only reports.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>

namespace apart {

class ProgressEstimate {
 public:
  // One progress report of the stage at `now` (seconds on any steady clock): the seconds left.
  // A report below the last one is the stage run again (the next dataset of an experiment): its
  // rate starts afresh.
  std::optional<double> remaining(double now, size_t done, size_t total) {
    if (!started_ || done < last_done_) started_ = true, start_ = now, start_done_ = done;
    last_done_ = done;
    const double elapsed = now - start_;
    if (total == 0 || done >= total || done <= start_done_ || elapsed < 2) return std::nullopt;
    return elapsed * static_cast<double>(total - done) / static_cast<double>(done - start_done_);
  }

  // "about 40 s left", "about 12 min left", "about 3.5 h left".
  static std::string text(double seconds) {
    char out[48];
    if (seconds < 90) std::snprintf(out, sizeof out, "about %.0f s left", std::ceil(seconds));
    else if (seconds < 5400) std::snprintf(out, sizeof out, "about %.0f min left", std::ceil(seconds / 60));
    else std::snprintf(out, sizeof out, "about %.1f h left", seconds / 3600);
    return out;
  }

 private:
  bool started_ = false;
  double start_ = 0;
  size_t start_done_ = 0, last_done_ = 0;
};

}  // namespace apart
