#!/usr/bin/env bash
# Installs the Debian 12 packages roadvib needs, only those that are missing (run as root).
# Debian packages only: no downloads at build time, no vendored libraries.
set -euo pipefail
packages=(
  g++ cmake ninja-build pkg-config
  libginac-dev libcln-dev          # symbolic code generator
  libeigen3-dev                    # dense and sparse linear algebra
  libsuitesparse-dev libopenblas-dev  # CHOLMOD over OpenBLAS (an optimised BLAS, not the reference one)
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev  # ground mesher (TBB: CGAL Parallel_tag)
  libtomlplusplus-dev libcli11-dev libfmt-dev  # case files, options, formatting
  libgtest-dev libexpat1-dev       # tests (expat: XML check of the VTU snapshots)
  libfftw3-dev                     # spectra, convolution with the Green's functions
  libhdf5-dev                      # the Green's functions' cache (HDF5 files)
  nlohmann-json3-dev               # JSON reports
  gnuplot-nox fonts-dejavu-core    # PNG plots (and a font for their labels)
  python3-vtk9                     # tests: the VTU/PVD snapshots read back by VTK's own readers
  libopenmpi-dev openmpi-bin       # the ground step over MPI ranks (optional for a build: found if present)
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup: all ${#packages[@]} packages present"
fi
