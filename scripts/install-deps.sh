#!/usr/bin/env bash
# Installs apart's build and test dependencies from Debian 12 packages (needs root).
# Safe to run again: apt-get skips what is already installed.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libboost-graph-dev
  libocct-data-exchange-dev libocct-modeling-algorithms-dev libocct-modeling-data-dev
  libocct-foundation-dev libocct-ocaf-dev libocct-visualization-dev
  libtbb-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libcsv-dev libmimalloc-dev robin-map-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  graphviz gnuplot-nox
  pybind11-dev python3-dev python3-pytest python3-numpy python3-jsonschema
  python3-venv python3-pip python3-setuptools
  slurm-wlm munge
  mkdocs doxygen
  clang-14 libclang-rt-14-dev libfuzzer-14-dev
)
# Wanted but not required: the exploded-view page needs npm at build time, its pictures and its
# test headless Chromium; without them apart still builds and the test says it skipped.
optional=(nodejs chromium ompl-demos)
updated=0
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  as_root=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "install-deps: missing ${missing[*]}; run as root" >&2; exit 1; }
    as_root=(sudo)
  fi
  echo "install-deps: installing ${missing[*]}" >&2
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  updated=1
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi
as_root=()
[ "$(id -u)" -ne 0 ] && as_root=(sudo)
for p in "${optional[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" && continue
  if [ "$updated" -eq 0 ]; then "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update || true; updated=1; fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$p" ||
    echo "install-deps: could not install $p (optional; see docs/dependencies.md)" >&2
done
# Debian ships npm apart from nodejs; other builds of nodejs bring their own.
if ! command -v npm >/dev/null; then
  if [ "$updated" -eq 0 ]; then "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update || true; updated=1; fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends npm ||
    echo "install-deps: could not install npm (optional: apart explode then writes the glTF without its page)" >&2
fi
