#!/usr/bin/env bash
# The documentation site: writes docs/reference/options.md from the option schema, stages docs/ with
# README.md as its front page and the C++ API reference (Doxygen, from lib/'s headers) as api/, and
# builds the site into out/site/ with MkDocs (warnings are errors in both).
#   bash scripts/docs.sh           # after a build (bash scripts/build.sh)
#   bash scripts/docs.sh --check   # the test: the reference must be current, the site must build
set -euo pipefail
cd "$(dirname "$0")/.."
reference=docs/reference/options.md
# Doxygen writes the API reference into the staged pages, so MkDocs copies it and checks links to it.
api_reference() {
  (cat Doxyfile; echo "OUTPUT_DIRECTORY = $1") | doxygen - || { echo "docs: the API reference has warnings (above)" >&2; exit 1; }
}
if [ "${1:-}" = "--check" ]; then
  generator=${2:-build/tools/option-reference}  # the test passes its build's
  if ! "$generator" | diff -u "$reference" - >&2; then
    echo "docs: $reference is not what the option schema gives: run bash scripts/docs.sh" >&2
    exit 1
  fi
  # Staged and built in a folder of its own, so that the test writes nothing in the tree.
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  python3 scripts/docs_stage.py . "$work/src"
  api_reference "$work/src"
  sed "s|^docs_dir: .*|docs_dir: $work/src|" mkdocs.yml > "$work/mkdocs.yml"
  mkdocs build --strict --quiet --config-file "$work/mkdocs.yml" --site-dir "$work/site"
  echo "docs: the reference is current and the site builds" >&2
  exit 0
fi
build/tools/option-reference > "$reference"
python3 scripts/docs_stage.py . build/docs-src
api_reference build/docs-src
mkdocs build --strict --quiet --config-file mkdocs.yml
echo "docs: built out/site/index.html" >&2
