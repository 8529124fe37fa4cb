#!/usr/bin/env bash
# A full disk, a read-only file system and a folder the user may not write: every writer says the
# system's reason, exits 2 and leaves no half-written file. Needs root (mount, setpriv); otherwise
# it is skipped (exit 77) with the reason.
# usage: disk_errors.sh APART CONFIG_TEMPLATE DATA_DIR SCRATCH [STEP_FILE]
set -uo pipefail
apart=$1 template=$2 data=$3 scratch=$4 step=${5:-}
if [ "$(id -u)" -ne 0 ]; then echo "skipped: needs root to mount a small tmpfs"; exit 77; fi
umount "$scratch/full" "$scratch/ro" 2>/dev/null
rm -rf "$scratch" && mkdir -p "$scratch/full" "$scratch/ro" "$scratch/denied"
if ! mount -t tmpfs -o size=64k tmpfs "$scratch/full" 2>/dev/null; then echo "skipped: cannot mount a tmpfs here"; exit 77; fi
trap 'umount "$scratch/full" "$scratch/ro" 2>/dev/null' EXIT
stack="$data/box-stack/assembly.yaml"
"$apart" plan "$stack" --json > "$scratch/plan.json" || exit 1
sed "s|OUTDIR|$scratch/full/out|; s|DATA|$data|g" "$template" > "$scratch/small.yaml"
dd if=/dev/zero of="$scratch/full/filler" bs=4k 2>/dev/null  # until the disk is full

failures=0
# expect REASON COMMAND...: exit 2, the reason in the message, no *.part file left anywhere.
expect() {
  local reason=$1; shift
  local out code
  out=$("$@" 2>&1 >/dev/null); code=$?
  if [ "$code" -ne 2 ] || ! grep -q "$reason" <<< "$out"; then
    echo "FAIL ($code): $* -> $out"; failures=$((failures + 1))
  else
    echo "ok: ${out##*$'\n'}"
  fi
  if [ -n "$(find "$scratch" -name '*.part' 2>/dev/null)" ]; then echo "FAIL: a .part file was left"; failures=$((failures + 1)); fi
}
full="No space left on device"
expect "$full" "$apart" precedence "$stack" --graph andor --save-precedence "$scratch/full/p.yaml"
expect "$full" "$apart" explode "$stack" "$scratch/plan.json" --out "$scratch/full/view"
expect "$full" "$apart" plan "$stack" --solver bnb --dot "$scratch/full/tree.dot"
expect "$full" "$apart" run "$scratch/small.yaml"
[ -z "$step" ] || expect "$full" "$apart" import-step "$step" "$scratch/full/motor.yaml"

mount --bind -o ro "$scratch/ro" "$scratch/ro" 2>/dev/null || mount -o remount,bind,ro "$scratch/ro"
expect "Read-only file system" "$apart" precedence "$stack" --graph andor --save-precedence "$scratch/ro/p.yaml"

chmod 0555 "$scratch/denied"
nobody=(setpriv --reuid=65534 --regid=65534 --clear-groups)
if "${nobody[@]}" test -x "$apart" 2>/dev/null; then
  expect "Permission denied" "${nobody[@]}" "$apart" precedence "$stack" --graph andor --save-precedence "$scratch/denied/p.yaml"
else
  echo "not checked: user nobody cannot run $apart here"
fi
exit $((failures > 0))
