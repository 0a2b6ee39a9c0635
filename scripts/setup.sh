#!/usr/bin/env bash
# Installs the Debian 12 packages facet needs to build, run and test. Idempotent; run as root
# (or with sudo available). Prints what it installs.
set -euo pipefail

packages=(
  build-essential cmake git pkg-config
  pocl-opencl-icd ocl-icd-opencl-dev opencl-headers opencl-clhpp-headers clinfo   # OpenCL on the CPU
  libopenimageio-dev openimageio-tools                                            # EXR I/O
  libglm-dev                                                                      # reference vectors
  libcli11-dev libfmt-dev nlohmann-json3-dev                                      # CLI, text, JSON
  libboost-math-dev                                                               # quadrature (Gaussian NDF constant)
  libmpfr-dev libgmp-dev                                                          # the 100-bit oracle of facet check
  libgtest-dev libbenchmark-dev                                                   # tests, benchmarks
  llvm-15                                                                         # llvm-dis-15: the vectorization guard reads PoCL's IR
  clang-15                                                                        # sanitizers and libFuzzer (scripts/fuzz.sh)
  slurm-wlm munge python3                                                         # the Slurm array-job test (tests/slurm_array.sh)
  python3-venv python3-dev pybind11-dev                                           # the Python package (facet._facet, pip install ., tests/python)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
echo "setup: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: done"
