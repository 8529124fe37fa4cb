#!/usr/bin/env bash
# expect.sh CODE PATTERN COMMAND...: runs COMMAND, passes when it exits with CODE (or any non-zero
# code for 'nonzero') and its output
# (stdout and stderr together) matches the extended regular expression PATTERN.
set -u
code=$1 pattern=$2
shift 2
output=$("$@" 2>&1)
actual=$?
if { [ "$code" = nonzero ] && [ "$actual" = 0 ]; } || { [ "$code" != nonzero ] && [ "$actual" != "$code" ]; }; then
  printf 'expected exit %s, got %s\n%s\n' "$code" "$actual" "$output"
  exit 1
fi
if [ -n "$pattern" ] && ! grep -qE -- "$pattern" <<<"$output"; then
  printf 'output does not match /%s/:\n%s\n' "$pattern" "$output"
  exit 1
fi
exit 0
