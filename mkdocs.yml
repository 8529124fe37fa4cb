# The documentation site: `bash scripts/docs.sh` stages docs/ with README.md as its front page and
# builds it here into out/site/ (warnings are errors: a broken link fails the build and the test).
site_name: apart
site_description: Exact disassembly and assembly planning from a product's geometry
docs_dir: build/docs-src
site_dir: out/site
use_directory_urls: false
theme:
  name: readthedocs
nav:
  - Home: index.md
  - Tutorials: tutorials.md
  - Commands: commands.md
  - Option reference: reference/options.md
  - Python API reference: reference/python.md
  - C++ API reference: api/index.html
  - Benchmarks: reference/benchmarks.md
  - Assembly files: assembly-files.md
  - Validation and real CAD: validation.md
  - Exact blocking: blocking.md
  - Precedence: precedence.md
  - Planning and solvers: planning.md
  - The library: library.md
  - Experiments: experiments.md
  - Datasets: datasets.md
  - Dependencies: dependencies.md
  - Tests: tests.md
  - Design: design.md
