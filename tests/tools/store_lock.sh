#!/usr/bin/env bash
# One writer per result store: while another process holds the store (here flock(1), as a
# running `apart run` does), a second run is refused with a message and writes nothing.
# usage: store_lock.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH
set -euo pipefail
apart=$1 template=$2 data=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch/out/small"
sed "s|OUTDIR|$scratch/out|; s|DATA|$data|g" "$template" > "$scratch/small.yaml"
store="$scratch/out/small/runs.jsonl"
touch "$store"
set +e
out=$(flock "$store" "$apart" run "$scratch/small.yaml" 2>&1)
code=$?
set -e
echo "$out"
test "$code" -eq 2
grep -q "the result store is in use by another apart process" <<< "$out"
test ! -s "$store"
# Once it is free the same run goes ahead.
"$apart" run "$scratch/small.yaml" > /dev/null 2>&1
test "$(wc -l < "$store")" -eq 6
