#!/usr/bin/env bash
# The Python package: installs it with pip into build/venv (Debian's python3 and python3-venv;
# scikit-build-core, NumPy, SciPy and pytest from PyPI), then runs its tests and the example.
# scripts/test.sh calls it after ctest. The wheel packs the module the CMake build made
# (build/python/facet), so facet_core is compiled once for the CLI, the tests and Python.
# With an argument, one half: "install" (mostly downloads: scripts/test.sh runs it beside ctest)
# or "test".
set -euo pipefail
cd "$(dirname "$0")/.."
step="${1:-all}"
if [ "$step" != test ]; then
  module=$(ls build/python/facet/_facet*.so 2>/dev/null | head -1)
  [ -n "$module" ] || { echo "python_test: build/python/facet/_facet*.so is missing: build the CMake project first" >&2; exit 1; }
  [ -x build/venv/bin/python ] || /usr/bin/python3 -m venv build/venv
  # --no-compile: no .pyc for the whole of NumPy, SciPy and Matplotlib (the install took 30 CPU-s
  # with them, 12 without); Python compiles the modules it imports when it imports them.
  build/venv/bin/python -m pip install -q --no-compile ".[test,examples]" \
    --config-settings=cmake.define.FACET_PREBUILT_MODULE="$PWD/$module" \
    --config-settings=build-dir=build/python-wheel
fi
if [ "$step" != install ]; then
  # The tests' PoCL cache (the default test preset's): the programs ctest built are not built again.
  # The example beside pytest: each is one process on one core (21 s and 6 s here, 2 cores).
  export POCL_CACHE_DIR="$PWD/build/pocl-test-cache"
  build/venv/bin/python examples/fit_ggx_to_beckmann.py --out build/fit_ggx_to_beckmann.png > build/example.log 2>&1 &
  example=$!
  build/venv/bin/python -m pytest -q tests/python || { wait $example || true; exit 1; }
  wait $example || { echo "python_test: the example failed (build/example.log):" >&2; cat build/example.log >&2; exit 1; }
  cat build/example.log
fi
