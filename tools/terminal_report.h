// The command line's Reporter: the library's messages as "stage: text" lines on stderr; progress
// as one line redrawn in place when stderr is a terminal, and as one line per finished stage when
// it is a log or a pipe (no carriage returns in files). `--quiet` silences both (errors are not
// messages: they still go to stderr).
#pragma once

#include "core/report.h"

namespace apart::cli {

// Set once from `--quiet` before a command runs.
void set_quiet(bool quiet);

Reporter terminal_reporter();

}  // namespace apart::cli
