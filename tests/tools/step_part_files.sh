#!/usr/bin/env bash
# Issue 34: a STEP file's part files (DOCUMENT_FILE) stay inside its folder, are regular files and
# are read once: a name outside the folder, a FIFO and two files naming each other are exit 2
# naming the file (on a6b7a78: loaded from outside, a hang, a segmentation fault after 12 s).
# Usage: step_part_files.sh APART DATA_DIR SCRATCH_DIR
set -u
apart=$1 data=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
expect2() {  # pattern, then the command
  local pattern=$1 out code
  shift
  out=$(timeout 60 "$@" 2>&1); code=$?
  [ "$code" = 2 ] || fail "exit $code, not 2: $out"
  grep -qE -- "$pattern" <<<"$out" || fail "no /$pattern/ in: $out"
}
src=$data/step-multi-file
# Outside the folder.
mkdir -p "$dir/up/inside" && cp "$src"/*.st* "$dir/up/inside/" && mv "$dir/up/inside/part-pin.stp" "$dir/up/"
sed -i "s/DOCUMENT_FILE('part-pin.stp'/DOCUMENT_FILE('..\/part-pin.stp'/" "$dir/up/inside/assembly.step"
expect2 "a part file is outside the STEP file's folder: .*assembly.step -> ../part-pin.stp" "$apart" inspect "$dir/up/inside/assembly.step"
# A FIFO for a part file.
mkdir -p "$dir/fifo" && cp "$src"/*.st* "$dir/fifo/" && rm "$dir/fifo/part-pin.stp" && mkfifo "$dir/fifo/part-pin.stp"
expect2 "a part file is not a regular file: .*assembly.step -> part-pin.stp" "$apart" inspect "$dir/fifo/assembly.step"
# Two files naming each other, and a file naming itself.
mkdir -p "$dir/cycle" && cp "$src"/*.st* "$dir/cycle/"
sed -i "s/^DATA;/DATA;\n#99990 = DOCUMENT_FILE('assembly.step','',\$,#99991,'',\$);\n#99991 = DOCUMENT_TYPE('');/" "$dir/cycle/part-block.stp"
expect2 "its part files name each other in a cycle: .*part-block.stp -> assembly.step" "$apart" inspect "$dir/cycle/assembly.step"
mkdir -p "$dir/self" && cp "$src"/*.st* "$dir/self/"
sed -i "s/DOCUMENT_FILE('part-pin.stp'/DOCUMENT_FILE('assembly.step'/" "$dir/self/assembly.step"
expect2 "in a cycle: .*assembly.step -> assembly.step" "$apart" inspect "$dir/self/assembly.step"
# The folder as shipped still loads.
"$apart" inspect "$src/assembly.step" >/dev/null 2>&1 || fail "the shipped multi-file STEP no longer loads"
echo "ok"
