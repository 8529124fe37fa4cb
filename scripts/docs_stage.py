"""Stages the documentation for MkDocs: docs/ as it is, and README.md as the front page (index.md)
with its links into docs/ made relative to it. Links to files of the repository outside docs/
(LICENSE, CITATION.cff) become their paths in code, since the site holds the docs, not the tree.

    python3 scripts/docs_stage.py SOURCE_ROOT STAGE_DIR
"""
import pathlib
import re
import shutil
import sys

root, stage = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
if stage.exists():
    shutil.rmtree(stage)
shutil.copytree(root / "docs", stage)
front = (root / "README.md").read_text(encoding="utf-8")


def link(match):
    text, target = match.group(1), match.group(2)
    if target.startswith(("http://", "https://", "#")):
        return match.group(0)
    if target.startswith("docs/"):
        return "[" + text + "](" + target[len("docs/"):] + ")"
    return text if text.strip("`") == target else text + " (`" + target + "`)"


(stage / "index.md").write_text(re.sub(r"\[([^\]]*)\]\(([^)]*)\)", link, front), encoding="utf-8")

# The Python API reference: the module's type stubs (python/apart.pyi, each function with its
# types and docstring), as a page of the site.
stubs = (root / "python" / "apart.pyi").read_text(encoding="utf-8")
(stage / "reference" / "python.md").write_text(
    "# Python API reference\n\n"
    "The `apart` module's type stubs (`python/apart.pyi`, installed beside the module by `pip install .`):\n"
    "every function and class with its types and what it does. How to use them: [the library](../library.md).\n\n"
    "```python\n" + stubs + ("" if stubs.endswith("\n") else "\n") + "```\n",
    encoding="utf-8")
