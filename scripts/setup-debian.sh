#!/usr/bin/env bash
# Installs what pointshell needs on Debian 12 (as root), by package name. Used by the README's two
# commands and by .ci/run.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
packages=(
  cmake g++ make pkg-config                  # toolchain
  libgtest-dev libgmock-dev libbenchmark-dev # tests, micro-benchmarks
  libeigen3-dev libsuitesparse-dev           # linear algebra, CHOLMOD / UMFPACK
  libopenblas0-serial                        # optimized single-threaded BLAS for CHOLMOD/UMFPACK (2x faster factors)
  libcgal-dev libnanoflann-dev               # point-set processing, kNN
  liblua5.4-dev                              # scripting
  libvtk9-dev libosmesa6-dev                 # VTK files, off-screen images
  libspectra-dev                             # sparse eigenproblems (natural frequencies)
  libfmt-dev libtbb-dev
  libcgal-demo                               # real scanned models for the tests
  calculix-ccx                               # the peer shell code of the benchmarks
)
apt-get update -q
apt-get install -y -q "${packages[@]}"
