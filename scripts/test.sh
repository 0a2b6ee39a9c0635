#!/usr/bin/env bash
# Sets up (idempotent), builds, and runs every test: ctest, then the Python package's (pip
# install . into build/venv, pytest tests/python, the example).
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
trap 'kill $install 2>/dev/null || true' EXIT
ctest --preset default
wait $install || { echo "test: the Python package's install failed (build/python-install.log):" >&2; cat build/python-install.log >&2; exit 1; }
bash scripts/python_test.sh test
