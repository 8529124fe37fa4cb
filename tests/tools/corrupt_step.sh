#!/usr/bin/env bash
# A STEP file with one corrupt entity line is refused naming the problem (exit 2), and
# OpenCASCADE prints nothing on stdout (it used to, in colour, breaking --json).
# usage: corrupt_step.sh APART STEP SCRATCH
set -euo pipefail
apart=$1 step=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
sed "s/^#30 = CARTESIAN_POINT.*/#30 = CARTESIAN_POINT ( 'NONE', ( ( ( ;/" "$step" > "$scratch/corrupt.step"
! cmp -s "$scratch/corrupt.step" "$step"
set +e
"$apart" inspect --json --no-contacts "$scratch/corrupt.step" > "$scratch/out.txt" 2> "$scratch/err.txt"
code=$?
set -e
cat "$scratch/err.txt"
test "$code" -eq 2
test ! -s "$scratch/out.txt"
grep -q "corrupt.step: the STEP file is corrupt: .*; at #30 (Count of Parameters is not 2 for cartesian_point)" "$scratch/err.txt"
