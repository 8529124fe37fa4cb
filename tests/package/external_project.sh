#!/usr/bin/env bash
# apart as a CMake package: install the build into a fresh prefix, build examples/ as a project of
# its own against it (find_package(apart); it sets no C++ standard: the targets carry cxx_std_20),
# and plan the Costa 2018 starter motor with it.
# usage: external_project.sh BUILD_DIR SOURCE_DIR SCRATCH
set -euo pipefail
build=$1 source=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
test -f "$scratch/prefix/lib/cmake/apart/apartConfig.cmake"
test -f "$scratch/prefix/include/apart/pipeline/pipeline.h"
! test -e "$scratch/prefix/include/apart/geometry/internal"   # CGAL types stay inside
cmake -S "$source/examples" -B "$scratch/examples" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$scratch/prefix" > "$scratch/configure.log"
cmake --build "$scratch/examples" -j"${APART_JOBS:-2}" > "$scratch/build.log"
data=$source/datasets
"$scratch/examples/inspect_assembly" "$data/box-stack/assembly.yaml" | grep -q "^4 parts, 3 contacts, 0 defects$"
out=$("$scratch/examples/plan_two_solvers" "$data/costa2018-starter-motor/StarterMotor.step" deflection=0.1 repair=all \
      clearance=0.2 directions=cad exclude=Shaft-1,Pinon-1,RubberStopper-1 fixed=DriveGearCasing-1 \
      tools="$data/costa2018-starter-motor/tools.txt")
echo "$out"
# The Costa 2018 configuration-1 optimum, as papers/costa2018/results.md has it (2.536).
grep -q "^exact: cost 2.53[0-9]* (proven optimal), Bolt-1, Bolt-2, Screw-1, Screw-2, CoverCap-1" <<< "$out"
grep -q "^bnb: cost 2.53[0-9]* (proven optimal)" <<< "$out"
set +e
bad=$("$scratch/examples/plan_two_solvers" "$data/box-stack/assembly.yaml" clearance=-1 2>&1)
code=$?
set -e
test "$code" -eq 2 && grep -q "clearance must not be negative" <<< "$bad"
sed "s|OUTDIR|$scratch/out|; s|DATA|$data|g" "$source/tests/tools/configs/small.yaml" > "$scratch/small.yaml"
"$scratch/examples/run_config" "$scratch/small.yaml" 2>/dev/null | grep -q "^6 runs, 0 resumed"
echo "external project: installed, found, built and planned the starter motor"
