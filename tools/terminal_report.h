// The command line's Reporter: the library's messages as "stage: text" lines on stderr, and its
// progress as one line redrawn in place, only when stderr is a terminal (a log or a pipe gets
// the messages alone, one line each). --quiet-style silence is an empty Reporter.
#pragma once

#include "core/report.h"

namespace apart::cli {

Reporter terminal_reporter();

}  // namespace apart::cli
