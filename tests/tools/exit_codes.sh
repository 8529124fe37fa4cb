#!/usr/bin/env bash
# The exit-code table (docs/commands.md), one command per row and kind: 0 done, 1 the assembly has defects,
# 2 usage errors and input that cannot be read (or an output that cannot be written), 4 no plan
# (none exists, or the budget or a guard stopped the search first). 3, an internal error, has no
# command that should cause it; every case that once did is a test under cli.bad.*.
# usage: exit_codes.sh APART DATA_DIR SCRATCH
set -u
apart=$1 data=$2 scratch=$3
mkdir -p "$scratch"
printf 'units: mm\nparts:\n  - name: a\n    box: [[0,0,0],[2,2,2]]\n  - name: b\n    box: [[1,0,0],[3,2,2]]\n' > "$scratch/overlap.yaml"
stack=$data/box-stack/assembly.yaml
failures=0
row() {  # CODE WHAT COMMAND...
  local want=$1 what=$2; shift 2
  "$@" > /dev/null 2>&1
  local got=$?
  if [ "$got" -ne "$want" ]; then echo "FAIL: $what: exit $got, the docs say $want: $*"; failures=$((failures + 1)); else echo "ok $want: $what"; fi
}
row 0 "a valid assembly" "$apart" inspect "$stack"
row 0 "a plan" "$apart" plan "$stack"
row 0 "--help" "$apart" plan --help
row 0 "--version" "$apart" --version
row 0 "--quiet after the subcommand" "$apart" plan "$stack" --quiet
row 1 "overlapping parts" "$apart" inspect "$scratch/overlap.yaml"
row 2 "no subcommand" "$apart"
row 2 "an unknown subcommand" "$apart" frobnicate
row 2 "an unknown option" "$apart" plan "$stack" --frobnicate
row 2 "a missing argument" "$apart" plan
row 2 "a value that is no number" "$apart" plan "$stack" --seed abc
row 2 "an option that does not apply (graph)" "$apart" precedence "$stack" --graph ndbg --dot "$scratch/x.dot"
row 2 "an option that does not apply (solver)" "$apart" plan "$stack" --solver exact --dot "$scratch/x.dot"
row 2 "an option that does not apply (deterministic solver, --seed)" "$apart" plan "$stack" --solver exact --seed 3
row 2 "an option the solver cannot keep (mwp, --connected)" "$apart" plan "$stack" --solver mwp --connected
row 2 "an option that needs another (ndbg --part without --svg)" "$apart" ndbg "$stack" --part top
"$apart" plan --json "$stack" > "$scratch/plan.json" 2> /dev/null
row 2 "an option that does not apply (explode --step without a picture)" "$apart" explode "$stack" "$scratch/plan.json" --out "$scratch/view" --step 1
row 2 "geometry asked of a precedence file" "$apart" inspect "$data/srinivasan2000/fig03-machine-vice.yaml"
row 2 "a file that does not exist" "$apart" inspect "$scratch/missing.yaml"
row 2 "an unknown solver" "$apart" plan "$stack" --solver frobnicate
row 4 "no plan exists" "$apart" plan "$data/interlocked-three/assembly.yaml"
row 4 "the node budget stops the search" "$apart" plan "$data/giri2019-cylinder/assembly.yaml" --solver bnb --node-limit 1
row 4 "the node budget stops the exact solver (before any plan: no first best plan)" "$apart" plan "$data/giri2019-cylinder/assembly.yaml" --solver exact --param incumbent=0 --node-limit 1
row 5 "the memory limit refuses the blocking table" "$apart" ndbg "$stack" --memory-limit 0.0001
[ -e "$scratch/x.dot" ] && { echo "FAIL: a refused option wrote its file"; failures=$((failures + 1)); }
exit $((failures > 0))
