#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The share of the noise that the 24-neighbor noise estimate measures on a plane, against its
# relative noise rho (the table of fine_noise_share() in
# include/CGAL/Nonlocal_denoising/internal/noise.h):
#   bash benchmark/run_saturation.sh
# A unit square (two triangles), 10K points, Gaussian noise of 0.2% to 2% of the radius (the
# benchmark scales the square into the unit sphere), seed 1. Prints rho, sigma-hat / sigma.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/benchmark/accuracy ] || bash scripts/setup.sh build
square=$(mktemp --suffix=.off)
trap 'rm -f "$square"' EXIT
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' > "$square"
echo "noise rho24 fine/sigma coarse/sigma"
for noise in 0.002 0.004 0.006 0.007 0.008 0.009 0.01 0.012 0.015 0.02; do
  NLD_ONLY=1 NLD_CONFIGS="k=0 it=1 est=1" ./build/benchmark/accuracy "$square" square 10000 "$noise" 1 1 2> /dev/null |
    grep 'est=1' | python3 -c '
import csv, re, sys
for r in csv.reader(sys.stdin):
    sigma = float(r[3]); v = dict(re.findall(r"\b([src]\d+)=([\d.e+-]+)", r[5]))
    print("%s %.3f %.3f %.3f" % (r[2], float(v["r24"]), float(v["s24"]) / sigma, float(v["c64"]) / sigma))'
done
