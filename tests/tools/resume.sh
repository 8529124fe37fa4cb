#!/usr/bin/env bash
# A run killed mid-write loses no finished record and a rerun resumes: run the small grid, cut the
# store's last record in half (as a kill during the write would), rerun, and check that exactly
# the cut run ran again and the tables equal the first run's (times aside).
# usage: resume.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH
set -euo pipefail
apart=$1 template=$2 data=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
sed "s|OUTDIR|$scratch/out|; s|DATA|$data|g" "$template" > "$scratch/config.yaml"
store="$scratch/out/small/runs.jsonl"
"$apart" run "$scratch/config.yaml" > /dev/null 2> "$scratch/first.txt"
cp "$scratch/out/small/runs.csv" "$scratch/first.csv"
test "$(wc -l < "$store")" -eq 6
# Keep five records and half of the sixth, without its newline.
head -n 5 "$store" > "$scratch/cut.jsonl"
tail -n 1 "$store" | head -c 40 >> "$scratch/cut.jsonl"
cp "$scratch/cut.jsonl" "$store"
"$apart" run "$scratch/config.yaml" > /dev/null 2> "$scratch/second.txt"
grep -q "resumed: 5 of 6 runs" "$scratch/second.txt"
test "$(grep -c '^\[' "$scratch/second.txt")" -eq 1   # one progress line: one run
test "$(wc -l < "$store")" -eq 6
strip() { cut -d, -f1-18,22-23,25- "$1"; }
diff <(strip "$scratch/first.csv") <(strip "$scratch/out/small/runs.csv")
# Nothing left to do: a third run runs nothing.
"$apart" run "$scratch/config.yaml" > /dev/null 2> "$scratch/third.txt"
grep -q "resumed: 6 of 6 runs" "$scratch/third.txt"
# --fresh starts over.
"$apart" run --fresh --jobs 2 "$scratch/config.yaml" > /dev/null 2> "$scratch/fresh.txt"
test "$(grep -c '^\[' "$scratch/fresh.txt")" -eq 6
diff <(strip "$scratch/first.csv") <(strip "$scratch/out/small/runs.csv")
echo "resumed after a cut record; fresh and parallel runs agree"
