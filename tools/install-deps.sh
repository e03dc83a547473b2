#!/usr/bin/env bash
# Installs the Debian 12 packages railcar needs, only those that are missing.
# Every dependency of the project is listed here and nowhere else.
set -euo pipefail
PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev        # Eigen 3.4: dense linear algebra (mass matrix solves, Newton)
  libyaml-cpp-dev      # yaml-cpp 0.7: vehicle and scenario files
  libcli11-dev         # CLI11 2.1: command line
  nlohmann-json3-dev   # nlohmann/json 3.11: summary.json and --json outputs
  libgtest-dev         # GoogleTest: test suite
  libbenchmark-dev     # Google Benchmark: wall time per simulated second
  libsimbody-dev       # Simbody 3.7: the multibody engine (--engine simbody)
  libfftw3-dev         # FFTW 3.3: spectra and PSD (railcar spectrum)
  python3 python3-sympy  # closed-form and compiled-engine generators (tools/derive_closedform.py, tools/derive_compiled.py) and their up-to-date tests
  libceres-dev         # Ceres 2.1: least squares of railcar calibrate
  python3-matplotlib python3-numpy  # figures: tools/plot.py, railcar run --plot, and their tests
  clang-14 libfuzzer-14-dev  # libFuzzer targets of the file parsers (tests/fuzz, docs/reliability.md)
  pybind11-dev python3-pybind11 python3-dev python3-pytest  # the Python module `import railcar` and its tests (python/, docs/python.md)
  python3-distributed python3-pandas  # railcar.study on a Dask cluster, its table (docs/distributed.md)
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
