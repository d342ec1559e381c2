#!/usr/bin/env bash
# Installs the Debian 12 packages Fascia needs to build, test and run.
# Run it plainly (`./scripts/install-deps.sh`): as root (a root container such as CI) it installs
# directly; as a user who may use sudo it calls sudo itself and says so. When every package is already
# installed it changes nothing and needs neither root nor the network.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
  libsuitesparse-dev libopenblas0-serial  # CHOLMOD, the default sparse direct solver, on an optimised BLAS
  libtinyxml2-dev  # the XML of .vtu files
  libgtest-dev libgmock-dev libbenchmark-dev
  calculix-ccx  # the outside reference of the validation suite (ccx)
  clang libfuzzer-14-dev libomp-14-dev  # the `fuzz` preset: libFuzzer harnesses, sanitizer tests (OpenMP for clang)
  python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module and its tests (docs/python.md)
  python3-matplotlib python3-venv python3-pip python3-setuptools python3-wheel  # its examples; `pip install .`
  python3-websockets chromium  # the viewer (`fascia view`) and its test in a real browser
)
# The viewer's page is bundled from npm packages: Debian's node and npm, unless a node with its
# own npm is installed already (NodeSource's nodejs, which Debian's npm would conflict with).
if ! command -v npm >/dev/null 2>&1; then PACKAGES+=(nodejs npm); fi
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then missing+=("$p"); fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi
SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "install-deps: missing packages: ${missing[*]}; run this script as root (sudo is not installed)" >&2
    exit 1
  fi
  SUDO=(sudo)
fi
echo "install-deps: installing ${missing[*]}${SUDO:+ (not root: through sudo)}"
APT=("${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get)
"${APT[@]}" update -qq
"${APT[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
