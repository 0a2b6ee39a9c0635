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
ctest --preset default
bash scripts/python_test.sh
