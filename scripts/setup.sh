#!/usr/bin/env bash
# Installs the Debian packages chainscope builds with (Debian 12). Safe to run again.
set -euo pipefail
packages=(
  build-essential cmake pkg-config git
  libboost-graph-dev libboost-math-dev libeigen3-dev libhdf5-dev hdf5-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev libcairo2-dev libomp-dev
  python3 python3-h5py python3-numpy
)
# OpenMPI, which `sweep` and `bench` share their runs over (docs/sweep.md), and the tools the
# release suite checks chainscope's files with: ParaView's pvpython reads the XDMF files
# (tests/apps/test_paraview.cpp), pandas runs the recipes of docs/python.md, Chromium shows
# the report page (tests/apps/test_report.cpp). Installed without their recommendations
# (the ParaView manual alone is larger than ParaView; pandas would bring SciPy and
# Matplotlib, libopenmpi-dev a Fortran compiler).
tools=(
  openmpi-bin libopenmpi-dev python3-paraview python3-pandas chromium
)
missing_in() {
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_in "${packages[@]}")
mapfile -t missing_tools < <(missing_in "${tools[@]}")
if [ ${#missing[@]} -gt 0 ] || [ ${#missing_tools[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "setup: installing ${missing[*]} ${missing_tools[*]}" >&2
  $sudo apt-get update -q
  apt=($sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q)
  [ ${#missing[@]} -eq 0 ] || "${apt[@]}" "${missing[@]}"
  # --force-unsafe-io: dpkg does not sync each unpacked file to disk.
  [ ${#missing_tools[@]} -eq 0 ] || "${apt[@]}" --no-install-recommends -o Dpkg::Options::=--force-unsafe-io \
    "${missing_tools[@]}"
fi
