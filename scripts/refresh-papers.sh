#!/usr/bin/env bash
# The paper tables, plots and pictures the main job wrote to out/papers/, against the tracked ones
# in papers/. Without arguments it copies them over (then commit what changed); with --check it only
# says which differ and shows the start of each table's diff (timing columns differ from run to run).
# usage: bash scripts/refresh-papers.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
from=out/papers
[ -d "$from" ] || { echo "refresh-papers: $from does not exist: run bash scripts/main-job.sh first" >&2; exit 2; }
check=false
case "${1:-}" in
  "") ;;
  --check) check=true ;;
  *) echo "refresh-papers: unknown option '$1' (expected --check or nothing)" >&2; exit 2 ;;
esac
same=0 changed=0 new=0
while IFS= read -r -d '' file; do
  target=papers/${file#"$from"/}
  if [ ! -e "$target" ]; then
    new=$((new + 1)); echo "new:      $target"
  elif cmp -s "$file" "$target"; then
    same=$((same + 1)); continue
  else
    changed=$((changed + 1)); echo "differs:  $target"
    # diff exits 1 on a difference: under pipefail and set -e that would end the check at the first.
    if $check && [[ $target == *.md ]]; then { diff -u "$target" "$file" || true; } | sed -n '3,22p' | sed 's/^/    /'; fi
  fi
  $check || { mkdir -p "$(dirname "$target")"; cp "$file" "$target"; }
done < <(find "$from" -type f -print0 | sort -z)
echo "refresh-papers: $same the same, $changed differ, $new new$($check && echo " (nothing copied: --check)" || echo " (copied into papers/)")"
