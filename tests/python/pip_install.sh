#!/usr/bin/env bash
# `pip install .` into a fresh virtual environment (Debian's python3, offline, Debian's setuptools):
# the module imports from outside the tree, its type stubs are installed beside it, and it plans.
# The source is staged in a temporary folder (the files the packaging reads), so nothing is
# written in the tree; the CMake build given is reused (setup.py brings apart_python up to date).
#   pip_install.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
source_dir=$1 build_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/src/python"
cp "$source_dir/pyproject.toml" "$source_dir/setup.py" "$source_dir/README.md" "$work/src/"
cp "$source_dir/python/apart.pyi" "$work/src/python/"
/usr/bin/python3 -m venv --system-site-packages "$work/env"
APART_BUILD_DIR="$build_dir" "$work/env/bin/pip" install --no-build-isolation --no-deps --no-index --quiet "$work/src"
cd "$work"
site=$("$work/env/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["platlib"])')
test -f "$site/apart.pyi" || { echo "FAIL: no apart.pyi in $site" >&2; exit 1; }
ls "$site"/apart.cpython-*.so > /dev/null || { echo "FAIL: no module in $site" >&2; exit 1; }
APART_DATA="$source_dir/datasets" "$work/env/bin/python" - <<'PY'
import os
import apart
import sys
assert apart.__file__.startswith(sys.prefix), (apart.__file__, sys.prefix)  # the environment's copy, not build/python
loaded = apart.load_problem(os.path.join(os.environ["APART_DATA"], "box-stack/assembly.yaml"))
result = apart.solve(loaded["problem"], "exact")
# As `apart plan datasets/box-stack/assembly.yaml --solver exact` gives: the stack slides apart
# from the bottom up (cost 1.047: travel and two tool changes).
assert result.found and result.proven_optimal, result.stats
assert result.sequence == ["bottom", "middle", "top"] and round(result.cost, 3) == 1.047, (result.sequence, result.cost)
print("ok: installed at", apart.__file__, "; plan", result.sequence)
PY
