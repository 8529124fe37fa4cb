#!/usr/bin/env bash
# The main job: install, build, then run the experiment config experiments/inspect-datasets.txt:
# `apart inspect` on every shipped dataset (the starter-motor STEP with its stated repairs and
# clearance), one report per dataset in out/inspect/, and a summary table on stdout.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
mkdir -p out/inspect
printf '| dataset | options | verdict | seconds |\n|---|---|---|---|\n'
while read -r name file options; do
  case "$name" in ''|'#'*) continue ;; esac
  start=$EPOCHREALTIME
  # shellcheck disable=SC2086
  if ./build/tools/apart inspect "$file" $options >"out/inspect/$name.txt" 2>"out/inspect/$name.log"; then
    verdict=valid
  else
    verdict="INVALID: $(grep -c '^  .*: part ' "out/inspect/$name.txt") defects (see out/inspect/$name.txt)"
  fi
  printf '| %s | %s | %s | %.2f |\n' "$name" "${options:--}" "$verdict" "$(awk -v a="$start" -v b="$EPOCHREALTIME" 'BEGIN { print b - a }')"
done <experiments/inspect-datasets.txt
