#!/usr/bin/env bash
# Sets up (idempotent), builds, and runs every test: ctest, then the Python package's (pip
# install . into build/venv, pytest tests/python, the example), then a short libFuzzer run of
# each fuzz target (scripts/fuzz.sh; FACET_FUZZ_SMOKE_SECONDS each, default 4).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export POCL_CACHE_DIR="${POCL_CACHE_DIR:-$HOME/.cache/pocl}"
mkdir -p "$POCL_CACHE_DIR"
cmake --preset default
cmake --build --preset default
# The Python package's install, mostly downloads, runs beside ctest; its tests after it, in the
# PoCL cache that ctest filled.
bash scripts/python_test.sh install > build/python-install.log 2>&1 &
install=$!
# The fuzz targets' sanitizer build (clang-15, build-fuzz/) at the lowest priority, in the CPU
# time ctest leaves idle; each target then runs a few seconds on its corpus, after the Python tests.
nice -n 19 bash scripts/fuzz.sh build > build/fuzz-build.log 2>&1 &
fuzz_build=$!
trap 'kill $install $fuzz_build 2>/dev/null || true' EXIT
ctest --preset default
wait $install || { echo "test: the Python package's install failed (build/python-install.log):" >&2; cat build/python-install.log >&2; exit 1; }
bash scripts/python_test.sh test
wait $fuzz_build || { echo "test: the fuzz targets' build failed (build/fuzz-build.log):" >&2; tail -30 build/fuzz-build.log >&2; exit 1; }
bash scripts/fuzz.sh "${FACET_FUZZ_SMOKE_SECONDS:-4}"
