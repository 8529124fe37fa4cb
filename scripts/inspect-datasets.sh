#!/usr/bin/env bash
# Install, build, then run the list experiments/datasets.txt: `apart
# inspect` and `apart ndbg` on every shipped dataset (the starter-motor STEP with its stated
# repairs and clearance), one report per run in out/main/, and a summary table on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out/main
printf '| run | command | verdict | seconds |\n|---|---|---|---|\n'
while read -r name command file options; do
  case "$name" in ''|'#'*) continue ;; esac
  start=$EPOCHREALTIME
  # shellcheck disable=SC2086
  report="out/main/$name.txt"
  if ./build/tools/apart "$command" "$file" $options >"$report" 2>"out/main/$name.log"; then
    case "$command" in
      inspect) verdict=valid ;;
      ndbg) verdict=$(grep -E '^(separable|not separable)' "$report" | cut -c1-70) ;;
      *) verdict=done ;;
    esac
  else
    case "$command" in
      inspect) verdict="INVALID: $(grep -c '^  .*: part ' "$report") defects" ;;
      *) verdict="error: $(tail -n 1 "out/main/$name.log" | cut -c1-80)" ;;
    esac
  fi
  printf '| %s | %s %s | %s | %.2f |\n' "$name" "$command" "${options:-}" "$verdict" "$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')"
done <experiments/datasets.txt
