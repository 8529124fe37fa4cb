#!/usr/bin/env bash
# A folder of per-part OBJ files is an assembly: inspect names the parts by file, plan takes the
# sidecar's fixed base, a folder without meshes is refused with exit 2.
# usage: mesh_folder.sh APART SCRATCH
set -euo pipefail
apart=$1 scratch=$2
rm -rf "$scratch" && mkdir -p "$scratch/stack" "$scratch/empty"
cube() {  # FILE X0 Y0 Z0 SIZE_X SIZE_Y SIZE_Z: an axis-aligned box as OBJ
  local f=$1 x=$2 y=$3 z=$4 a=$5 b=$6 c=$7
  : > "$f"
  for i in 0 1 2 3 4 5 6 7; do
    echo "v $((x + (i & 1) * a)) $((y + ((i >> 1) & 1) * b)) $((z + ((i >> 2) & 1) * c))" >> "$f"
  done
  printf 'f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n' >> "$f"
}
cube "$scratch/stack/base.obj" 0 0 0 10 10 2
cube "$scratch/stack/block.obj" 2 2 2 6 6 4
cube "$scratch/stack/lid.obj" 2 2 6 6 6 1
printf 'units: mm\nparts:\n  base: {fixed: true}\n' > "$scratch/stack/apart.yaml"
out=$("$apart" inspect "$scratch/stack")
echo "$out"
grep -q "^valid:" <<< "$out"
for p in base block lid; do grep -q "^$p " <<< "$out"; done
plan=$("$apart" plan "$scratch/stack" 2>/dev/null)
echo "$plan"
test "$(grep -cE '^[0-9]+ +(block|lid) ' <<< "$plan")" -eq 2 || { echo "FAIL: block and lid are not the plan's steps"; exit 1; }
if grep -qE '^[0-9]+ +base ' <<< "$plan"; then echo "FAIL: the fixed base was removed"; exit 1; fi
set +e
err=$("$apart" inspect "$scratch/empty" 2>&1); code=$?
set -e
echo "$err"
test "$code" -eq 2 && grep -q "no mesh files" <<< "$err"
# Issue 34: an entry named like a mesh that is no regular file (a folder, a FIFO, a dangling
# link) was skipped silently, and the product planned without that part.
for odd in folder fifo dangling; do
  rm -rf "$scratch/odd" && cp -r "$scratch/stack" "$scratch/odd"
  case $odd in
    folder) mkdir "$scratch/odd/cover.stl" ;;
    fifo) mkfifo "$scratch/odd/cover.stl" ;;
    dangling) ln -s "$scratch/nowhere.stl" "$scratch/odd/cover.stl" ;;
  esac
  set +e
  err=$("$apart" inspect "$scratch/odd" 2>&1); code=$?
  set -e
  echo "$odd: $err"
  test "$code" -eq 2 && grep -q "cover.stl: named like a mesh file but not a regular file" <<< "$err" ||
    { echo "FAIL: the $odd cover.stl was not refused"; exit 1; }
done
