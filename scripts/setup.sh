#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs what the package needs on Debian 12 (as root, or with sudo), configures a build
# directory (Release) and builds the command-line program examples/nonlocal_denoise in it;
# with --all, every target (the tests, the examples, the benchmark; Open MPI installed for
# the MPI program).
#   bash scripts/setup.sh [--all] [build-dir (default build)] [extra cmake arguments...]
# Another target later: cmake --build build -j2 --target accuracy
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
all=0
if [ "${1:-}" = "--all" ]; then
  all=1
  shift
fi
build=${1:-build}
shift || true
packages="cmake g++ make libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev libtbb-dev catch2"
# With --all, Open MPI too: the tiled path's MPI program (examples/nonlocal_denoise_mpi) and its test.
if [ "$all" = 1 ]; then packages="$packages libopenmpi-dev openmpi-bin"; fi
if [ "$(dpkg-query -W -f='${Status}\n' $packages 2>/dev/null | grep -c '^install ok installed')" -ne "$(echo $packages | wc -w)" ]; then
  apt_install $packages
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "$@"
if [ "$all" = 1 ]; then
  cmake --build "$build" -j2
else
  cmake --build "$build" -j2 --target nonlocal_denoise
fi
