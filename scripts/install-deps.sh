#!/usr/bin/env bash
# Installs the Debian 12 packages taut needs to build and test, when they are missing.
# Safe to run repeatedly; does nothing when everything is present.
set -euo pipefail

packages=(
  build-essential cmake make pkg-config
  libeigen3-dev        # vectors and sparse matrices
  libsuitesparse-dev   # CHOLMOD sparse Cholesky (NNLS of the tightening engine), UMFPACK, KLU (taut adsorb)
  libcli11-dev         # command-line parsing
  nlohmann-json3-dev   # JSON curve files and --json output
  libfmt-dev           # formatting of tables and messages
  libhomfly-dev libgc-dev  # HOMFLY-PT polynomial (identification); libhomfly allocates with Boehm GC
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev     # bench/
  libmuparser-dev      # surfaces given as expressions (taut adsorb --surface expr:...)
  libsqlite3-dev       # the results store of taut atlas
  librsvg2-dev poppler-utils  # figures as PDF and PNG (taut plot -o F.pdf); pdftoppm in its test
  chromium             # the browser test of the HTML reports (headless)
  admesh               # the test that a standard tool reads taut's STL meshes
  libopenmpi-dev openmpi-bin  # cluster runs of taut atlas --mpi (and its test under mpirun)
  clang libclang-rt-14-dev    # make fuzz: the parsers under libFuzzer with ASan and UBSan
  python3-dev pybind11-dev python3-numpy python3-pytest  # the Python module and its tests
)
# Node.js and npm bundle three.js into the report viewer at build time. A machine may already
# have them from elsewhere (NodeSource's nodejs includes npm and conflicts with Debian's npm).
if ! command -v npm > /dev/null 2>&1 || ! command -v node > /dev/null 2>&1; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
