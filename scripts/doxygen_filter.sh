#!/usr/bin/env bash
# Doxygen's input filter: the code documents itself with plain // comments (a comment above a
# declaration says what it is; one after a member's semicolon, what it holds). Doxygen reads
# only its own markers, so both become them: "//" above -> "///", "; //" after -> "; ///<".
exec sed -E -e 's#^([[:space:]]*)//( |$)#\1///\2#' -e 's#;([[:space:]]+)// #;\1///< #' "$1"
