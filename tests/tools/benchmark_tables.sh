#!/usr/bin/env bash
# The generated benchmark tables: a table per family, times in their units, counters as columns,
# aggregates left out (they repeat the runs); the tables inside the docs' pages are what the kept
# run gives (docs/reference/data/), and a table typed by hand with a time in it is refused.
# usage: benchmark_tables.sh SOURCE_DIR SCRATCH
set -euo pipefail
src=$1 out=$2/benchmarks.md
mkdir -p "$2"
python3 "$src/scripts/benchmark_tables.py" "$out" "Sample" "$src/tests/tools/benchmarks/sample.json"
cat "$out"
grep -qx '### bare_step' "$out"
grep -qx '2026-12-24T08:00:00+00:00 on ci, 2 CPUs.' "$out"
grep -qx '| benchmark | wall | CPU | parts | steps | proven | units |' "$out"
grep -qx '| bare_step/As1 | 1.52 s | 1.48 s | 18 | 17 | 1 | 0 |' "$out"
grep -qx '| bare_step/Bowden | 19.7 s | 19 s | 20 | -1 | 1 | 2 |' "$out"
grep -qx '| BM_GridToGreedyPlan/10 | 690 ms | 700 ms | 1000 |' "$out"
! grep -q '_mean' "$out"

# A page's marked table is filled from the data, and then checks clean.
data=$2/data page=$2/page.md
mkdir -p "$data"
cp "$src/tests/tools/benchmarks/sample.json" "$data/realcad_benchmark.json"
printf 'Intro.\n\n<!-- benchmark table: family realcad_benchmark bare_step -->\nstale\n<!-- end benchmark table -->\n\nAfter.\n' > "$page"
python3 "$src/scripts/doc_tables.py" fill "$data" "$page"
cat "$page"
grep -qx '| bare_step/As1 | 1.52 s | 1.48 s | 18 | 17 | 1 | 0 |' "$page"
! grep -q stale "$page"
grep -qx 'After.' "$page"
python3 "$src/scripts/doc_tables.py" check "$data" "$page"
# Edited by hand: the check fails and says so.
sed -i 's/| 1.52 s |/| 1.20 s |/' "$page"
if python3 "$src/scripts/doc_tables.py" check "$data" "$page" 2> "$2/err"; then echo "a hand-edited table passed" >&2; exit 1; fi
grep -q "not what" "$2/err"
# A typed timing outside the marks, and a table whose run is missing, are refused by name.
printf '| case | time |\n|---|---|\n| as1 | 1.0 s |\n' > "$2/typed.md"
if python3 "$src/scripts/doc_tables.py" check "$data" "$2/typed.md" 2> "$2/err"; then echo "a typed timing passed" >&2; exit 1; fi
grep -q "typed.md:3: a typed timing" "$2/err"
printf '<!-- benchmark table: family realcad_benchmark no_such_family -->\n<!-- end benchmark table -->\n' > "$2/missing.md"
if python3 "$src/scripts/doc_tables.py" check "$data" "$2/missing.md" 2> "$2/err"; then echo "a missing run passed" >&2; exit 1; fi
grep -q "no runs of no_such_family" "$2/err"

# A run's text is data: a name with '|', a line break and '<!--' stays in its one cell, opens no
# comment that would hide the marks, and the page checks clean again.
python3 - "$src/tests/tools/benchmarks/sample.json" "$data/realcad_benchmark.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["benchmarks"][0]["name"] = "bare_step/As1|x<!-- y\nz"
d["context"]["host_name"] = "h|o<st"
json.dump(d, open(sys.argv[2], "w"))
PY
python3 "$src/scripts/doc_tables.py" fill "$data" "$page"
grep -qF '| bare_step/As1\|x&lt;!-- y z | 1.52 s |' "$page"
[ "$(grep -c -- '<!--' "$page")" = 2 ]  # the two marks only
grep -qx 'After.' "$page"
python3 "$src/scripts/doc_tables.py" check "$data" "$page"

# The docs themselves: every page's tables are what docs/reference/data gives, none typed.
cd "$src"
python3 scripts/doc_tables.py check docs/reference/data README.md docs/*.md
python3 scripts/benchmark_tables.py "$2/all.md" "Benchmarks" \
  docs/reference/data/*_benchmark.json
diff -u docs/reference/benchmarks.md "$2/all.md" || { echo "docs/reference/benchmarks.md is not what docs/reference/data gives" >&2; exit 1; }
echo "benchmark tables: generated and current"
