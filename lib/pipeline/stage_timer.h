// How long a pipeline stage took, said when it ends ("joints: 0.42 s").
#pragma once

#include "core/report.h"

#include <chrono>
#include <cstdio>
#include <string>

namespace apart {

// Reports how long a stage took when it ends.
class StageTimer {
 public:
  StageTimer(const Reporter& report, std::string stage)
      : report_(report), stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    std::chrono::duration<double> took = std::chrono::steady_clock::now() - start_;
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", took.count());
    report_.message(stage_, text);
  }

 private:
  const Reporter& report_;
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace apart
