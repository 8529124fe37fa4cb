#!/usr/bin/env bash
# Sanitizers and fuzzing: an AddressSanitizer + UndefinedBehaviorSanitizer build (clang, build
# type Sanitize, with libFuzzer's coverage) of the library, its tests, the command line and the
# parsers' fuzz targets, in build-sanitize/. Runs every unit test and the command-line tests
# with halt_on_error (not the STEP, Python, package, Slurm and browser tests: they exercise
# OpenCASCADE, pybind11, CMake and Chromium more than apart, and would double the time), then
# each fuzzer for FUZZ_SECONDS (default 60) from a seed corpus of the shipped datasets and test
# inputs. A crash stops the script (non-zero) with its input saved in build-sanitize/findings/;
# keep it in tests/fuzz/regressions/<target>/ once fixed. Takes about 27 minutes here.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
build=${APART_SANITIZE_BUILD:-build-sanitize}
seconds=${FUZZ_SECONDS:-60}
jobs=${APART_JOBS:-2}
start=$(date +%s)
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Sanitize -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
      -DAPART_FUZZ=ON -DAPART_BUILD_PYTHON=OFF -DAPART_BUILD_EXAMPLES=OFF -DAPART_BUILD_BENCHMARKS=OFF > "$build/configure.log"
cmake --build "$build" -j"$jobs"
echo "sanitize: built in $(( $(date +%s) - start )) s" >&2
export ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:detect_stack_use_after_return=0
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# Leaks that are CGAL's, each argued in the file (the sweep left by an exception on overflow).
export LSAN_OPTIONS=suppressions=$PWD/tests/sanitize/lsan.supp:print_suppressions=0
# The Chromium page test, the STEP tests (LeakSanitizer reports allocations made inside
# OpenCASCADE, e.g. its meshing's Poly_PolygonOnTriangulation, as leaked) and the heavy
# integration tests are left to the ordinary run (the
# heavier stick-maze cases too: the interlocked square-peg one runs here). So is
# Overlap.NonManifoldIntersectionIsDecidedByNefPolyhedra: on its input (an intersection that is no
# manifold) CGAL 5.5's corefinement returns false at once in the release build, but in this clang
# -O1 sanitized build it did not return within 900 s (in append_patches_to_triangle_mesh): a
# difference to look into (issue 14), not hidden: the release test runs it.
ctest --test-dir "$build" -j"$jobs" --output-on-failure --timeout 900 \
      -E '^(StarterMotor|Step|BrepHealing|DropJoints|package\.|python\.|slurm\.|cli\.explode\.page_in_chromium|cli\.explode\.product_half_the_frame|cli\.inspect\.step_defects|cli\.inspect\.realcad_|cli\.plan\.realcad_|cli\.plan\.toolhead_|cli\.plan\.keep_together|Overlap\.NonManifoldIntersectionIsDecidedByNefPolyhedra|cli\.ndbg\.defective_solids_are_refused|cli\.bad\.corrupt_step|cli\.bad\.step_part_files|cli\.bad\.step_crashes_opencascade|cli\.plan\.bare_step_defaults|cli\.plan\.slanted_key_on_continuous_cells|StickMaze\.(Octagonal|EighteenSticks|Separable|LooseDecimal).*|ContinuousAgrees\.StickMaze.*|cli\.ndbg\.stick_maze_separable|GeneticSolver\.RepairFindsPlansOnTwentyPartProblems|LargeProblems\.EverySolverFindsTheOnlyOrderOfA130PartStack)'
echo "sanitize: tests passed at $(( $(date +%s) - start )) s" >&2
# Fuzzing: each target from the datasets and test inputs of its kind, for $seconds seconds.
mkdir -p "$build/findings"
corpus() {  # target, then files for its seed corpus
  local target=$1 dir="$build/corpus/$1"
  shift
  rm -rf "$dir" && mkdir -p "$dir"
  local prefix=${PREFIX_BYTE:-}
  for f in "$@"; do
    [ -f "$f" ] || continue
    if [ -n "$prefix" ]; then { printf "$prefix"; cat "$f"; } > "$dir/$(echo "$f" | tr / _)"; else cp "$f" "$dir/$(echo "$f" | tr / _)"; fi
  done
  cp tests/fuzz/regressions/"$target"/* "$dir/" 2>/dev/null || true
  echo "$dir"
}
fuzz() {  # target, corpus folder
  echo "sanitize: fuzzing $1 for $seconds s" >&2
  "$build/tests/fuzz/$1" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix="$build/findings/$1-" "$2" 2> "$build/findings/$1.log" || { tail -n 40 "$build/findings/$1.log"; exit 1; }
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$build/findings/$1.log" | tr '\n' ' ' >&2; echo >&2
}
shopt -s nullglob
fuzz fuzz_assembly_yaml "$(corpus fuzz_assembly_yaml datasets/*/assembly.yaml tests/tools/*.yaml tests/tools/bad/*.yaml)"
fuzz fuzz_mesh "$(PREFIX_BYTE='\x00' corpus fuzz_mesh datasets/peg-through-hole/*.off)"
fuzz fuzz_precedence "$(corpus fuzz_precedence datasets/srinivasan2000/*.yaml tests/tools/vice-precedence.yaml tests/tools/bad/precedence-*.yaml)"
fuzz fuzz_config "$(corpus fuzz_config tests/tools/configs/*.yaml papers/*/*.yaml tests/tools/bad/*budget*.yaml)"
"$build/tools/apart" plan --json datasets/giri2019-connecting-rod/assembly.yaml --axes --two-step --solver exact \
    --objective removals > "$build/plan-two-step.json" 2>/dev/null
fuzz fuzz_plan_json "$(corpus fuzz_plan_json tests/tools/bad/*.json "$build/plan-two-step.json")"
fuzz fuzz_tools_directions "$(PREFIX_BYTE='\x00' corpus fuzz_tools_directions datasets/costa2018-starter-motor/tools.txt tests/tools/*tools*.txt)"
# Names into the writers, read back (issue 34): seeded with hostile names and the datasets' files.
fuzz fuzz_writers "$(corpus fuzz_writers tests/tools/bad/*.yaml datasets/box-stack/assembly.yaml)"
# STEP files through OpenCASCADE: leaks unchecked for this target alone (OpenCASCADE's own caches;
# tests/fuzz/fuzz_step.cpp), everything else as for the others. OpenCASCADE's reading, translation
# and meshing run in forked children (step/opencascade_child.h), so its crashes are refusals, not
# findings; a finding here is one in apart's own code around it. FUZZ_STEP_SECONDS (default the
# others' time; 0 skips it) for this target.
step_seconds=${FUZZ_STEP_SECONDS:-$seconds}
if [ "$step_seconds" -gt 0 ]; then
  seconds=$step_seconds ASAN_OPTIONS=$ASAN_OPTIONS:detect_leaks=0 fuzz fuzz_step "$(corpus fuzz_step datasets/step-multi-file/*.stp)"
fi
echo "sanitize: done in $(( $(date +%s) - start )) s" >&2
