#!/usr/bin/env bash
# Progress when stderr is a file: one line per finished stage, no carriage returns; --quiet: nothing
# at all on stderr, the result on stdout unchanged.
# usage: progress_lines.sh APART DATA_DIR SCRATCH
set -euo pipefail
apart=$1 data=$2 scratch=$3
mkdir -p "$scratch"
input=$scratch/unit-boxes.yaml  # unit boxes: a clearance of 0.4 is held back, which is said
printf 'units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[1,1,1]]\n  - name: b\n    box: [[1,0,0],[2,1,1]]\n' > "$input"
"$apart" inspect "$input" --clearance 0.4 > "$scratch/plan.txt" 2> "$scratch/stderr.txt"
cat "$scratch/stderr.txt"
if grep -q $'\r' "$scratch/stderr.txt"; then echo "FAIL: a carriage return in a log"; exit 1; fi
# (with the broad phase, two parts the clearance moved apart are no pair to check: said in a line of its own)
grep -qE "^check: (part pairs: [0-9]*/[0-9]* done|part pairs: none whose bounding boxes meet)$" "$scratch/stderr.txt" ||
  { echo "FAIL: no line for the finished check"; exit 1; }
grep -q "^clearance: part 'a': 8 of 8 vertices moved less" "$scratch/stderr.txt" || { echo "FAIL: the clearance messages are missing"; exit 1; }
test "$(grep -c "^check: part pairs" "$scratch/stderr.txt")" -eq 1 || { echo "FAIL: more than one line for a stage"; exit 1; }
"$apart" inspect "$input" --clearance 0.4 --quiet > "$scratch/plan-quiet.txt" 2> "$scratch/stderr-quiet.txt"
test ! -s "$scratch/stderr-quiet.txt" || { echo "FAIL: --quiet wrote:"; cat "$scratch/stderr-quiet.txt"; exit 1; }
"$apart" -q inspect "$input" --clearance 0.4 2> "$scratch/stderr-quiet2.txt" > /dev/null
test ! -s "$scratch/stderr-quiet2.txt" || { echo "FAIL: -q before the subcommand wrote to stderr"; exit 1; }
untimed() { sed -E 's/\([0-9.e-]+ s\)//' "$1"; }
diff <(untimed "$scratch/plan.txt") <(untimed "$scratch/plan-quiet.txt")
# An error is no message: --quiet still says it.
set +e
"$apart" inspect "$scratch/missing.yaml" --quiet 2> "$scratch/stderr-error.txt"
code=$?
set -e
test "$code" -eq 2 && grep -q "missing.yaml" "$scratch/stderr-error.txt"
echo "ok"
