#!/usr/bin/env bash
# The Python package: installs it with pip into build/venv (Debian's python3 and python3-venv;
# scikit-build-core, pybind11, NumPy, SciPy and pytest from PyPI), then runs its tests and the
# example. scripts/test.sh calls it after ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/venv/bin/python ] || /usr/bin/python3 -m venv build/venv
build/venv/bin/python -m pip install -q --upgrade pip
build/venv/bin/python -m pip install -q ".[test,examples]"
build/venv/bin/python -m pytest -q tests/python
build/venv/bin/python examples/fit_ggx_to_beckmann.py --out build/fit_ggx_to_beckmann.png
