#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The iteration ablation behind the default number of iterations (the discrepancy rule):
# NLD alone with 1 to 12 iterations, and the noise estimates at several scales, on the 18
# shapes of the full preset, 10K points, noise 1%, 2%, 3% and 0.3|E|; then
# benchmark/replay_iterations.py replays stopping rules on it.
#   bash benchmark/run_iterations.sh [output-dir]      (about 20 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-benchmark/results/iterations}
mkdir -p "$out"
[ -x build/benchmark/accuracy ] || bash scripts/setup.sh build
# CGAL's data meshes (libcgal-demo).
if [ ! -f /usr/share/doc/libcgal-demo/data.tar.gz ]; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq libcgal-demo
fi
data=build/cgal-data
if [ ! -d "$data/meshes" ]; then
  mkdir -p "$data"
  tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$data" --strip-components=1 \
    data/meshes/anchor.off data/meshes/armadillo.off data/meshes/cross.off
fi
cfg="k=0 it=1 est=1"
for i in 2 3 4 5 6 7 8 9 10 11 12; do cfg="$cfg;k=0 it=$i"; done
csv="$out/trace.csv"
: > "$csv"
{
  echo "command: bash benchmark/run_iterations.sh $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)"
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
} > "$out/run.txt"
for mesh in ../shared/data/punet15/*.off $data/meshes/anchor.off $data/meshes/armadillo.off $data/meshes/cross.off; do
  name=$(basename "$mesh" .off)
  for noise in 0.01 0.02 0.03 -0.3; do
    echo "== $name noise=$noise" >&2
    NLD_ONLY=1 NLD_CONFIGS="$cfg" ./build/benchmark/accuracy "$mesh" "$name" 10000 "$noise" 1 1 "$csv"
  done
done
python3 benchmark/replay_iterations.py "$csv" | tee "$out/replay.txt"
