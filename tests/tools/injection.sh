#!/usr/bin/env bash
# Issue 34: data never becomes a command. Each case below created a file through a shell line or
# gnuplot on a6b7a78; now nothing is created, and the work is done (or refused with exit 2).
# Usage: injection.sh APART DATA_DIR SCRATCH_DIR
set -u
apart=$1 data=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" && cd "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
pwned() { ls "$dir" | grep -q '^pwned' && fail "a command ran: $(ls "$dir" | grep '^pwned' | tr '\n' ' ')"; return 0; }

# 1. gnuplot: solver names holding a newline and "!touch", a backquote, a macro, quotes.
cat > c.yaml <<YAML
name: hostile
output: $dir/out
datasets:
  - {name: stack, file: $data/box-stack/assembly.yaml}
solvers:
  - {solver: greedy, name: "g\\n!touch $dir/pwned-bang"}
  - {solver: exact, name: "e\`touch $dir/pwned-backquote\`'\"@x"}
YAML
"$apart" run --fresh c.yaml >/dev/null 2>run.log || { cat run.log; fail "run"; }
store=$dir/out/hostile/runs.jsonl
[ -f "$store" ] || fail "no store"
if command -v gnuplot >/dev/null; then
  "$apart" plot "$store" --x parts --y cost --out "$dir/p.svg" >/dev/null 2>plot.log || { cat plot.log; fail "plot"; }
  grep -q '</svg>' p.svg || fail "no plot"
fi
pwned

# 2. Paths with quotes and shell syntax: they are file names, nothing else.
odd="$dir/z'; touch $dir/pwned-plot; echo '.svg"
"$apart" plot "$store" --x parts --y cost --out "$odd" >/dev/null 2>&1
pwned
"$apart" plan --json "$data/box-stack/assembly.yaml" > plan.json 2>/dev/null || fail "plan"
"$apart" explode "$data/box-stack/assembly.yaml" plan.json --out "$dir/ex" --png "x'; touch $dir/pwned-png; echo '.png" >/dev/null 2>&1
pwned
mkdir -p "bob's figures"
"$apart" plan "$data/box-stack/assembly.yaml" --dot "bob's figures/t.dot" --svg "bob's figures/t.svg" >/dev/null 2>dot.log
if command -v dot >/dev/null; then grep -q '</svg>' "bob's figures/t.svg" || { cat dot.log; fail "a quote in a folder name broke Graphviz"; }; fi
pwned
# 3. Names that would leave the output folder: a store whose experiment and dataset names are
#    paths; export-ompl writes its logs inside its folder all the same.
python3 - "$store" <<'PY'
import json, sys
lines = [json.loads(l) for l in open(sys.argv[1])]
for r in lines:
    r["experiment"], r["dataset"] = "../../escaped", "../up"
open(sys.argv[1], "w").write("".join(json.dumps(r) + "\n" for r in lines))
PY
mkdir -p "$dir/deep/ompl"
"$apart" export-ompl "$store" "$dir/deep/ompl" >/dev/null 2>ompl.log || { cat ompl.log; fail "export-ompl"; }
[ -z "$(ls "$dir/deep/ompl")" ] && fail "no OMPL log written"
ls "$dir" "$dir/deep" | grep -q escaped && fail "an OMPL log left its folder"

# 4. Hostile part names into DOT and SVG: a trailing backslash (it ended the DOT string), a quote
#    with a URL attribute after it, markup; Graphviz reads the DOT and the SVG has no link.
cat > hostile.yaml <<'YAML'
units: mm
parts:
  - {name: 'base\', box: [[0, 0, 0], [10, 10, 1]], fixed: true}
  - {name: 'lid" URL="javascript:alert(1)', box: [[0, 0, 1], [10, 10, 2]]}
  - {name: '<!--<script>alert(2)</script>', box: [[0, 0, 2], [10, 10, 3]]}
YAML
if command -v dot >/dev/null; then
  "$apart" plan hostile.yaml --axes --dot tree.dot --svg tree.svg >/dev/null 2>plan.log || { cat plan.log; fail "plan with hostile names"; }
  grep -q '</svg>' tree.svg || fail "no search tree SVG"
  grep -qi 'xlink:href\|<a ' tree.svg && fail "a link in the search tree's SVG"
  grep -q '<script' tree.svg && fail "a script tag in the search tree's SVG"
  "$apart" precedence hostile.yaml --axes --graph dbg --direction=0,0,1 --svg dbg.svg >/dev/null 2>prec.log || { cat prec.log; fail "precedence SVG"; }
  grep -qi 'xlink:href\|<a ' dbg.svg && fail "a link in the graph's SVG"
fi
pwned
echo "ok: no command ran, nothing left its folder"
