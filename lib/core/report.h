// Progress and messages from the library to whoever runs it: the command line, a Python script,
// a test. The library never writes to the terminal itself; every stage that has something to
// say takes a Reporter and calls it. An empty Reporter says nothing.
//
// Calls may come from worker threads (the mesh engine reports per direction on both cores);
// the library serialises its own calls, so a callback sees one call at a time per stage.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace apart {

struct Reporter {
  // `stage` has done `done` of `total` units (total 0: unknown); called often, cheap to ignore.
  std::function<void(const std::string& stage, size_t done, size_t total)> on_progress;
  // A line for people: a stage's summary or timing, a repair made, a warning.
  std::function<void(const std::string& stage, const std::string& text)> on_message;

  void progress(const std::string& stage, size_t done, size_t total) const {
    if (on_progress) on_progress(stage, done, total);
  }
  void message(const std::string& stage, const std::string& text) const {
    if (on_message) on_message(stage, text);
  }
  bool wants_progress() const { return static_cast<bool>(on_progress); }
};

}  // namespace apart
