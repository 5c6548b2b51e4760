#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Stopping rules against the best iteration count: benchmark/trace_iterations on the development
# or test set (10K points, noise 1/2/3% and 0.3|E|, 10 iterations, k from the data), with SURE's
# parts from a second, perturbed run (TRACE_SURE=0.1); then benchmark/replay_stopping.py replays
# the rules on the traces against the tuned rivals of benchmark/results/SET/rivals_10k.csv.
#   BUILD=build bash benchmark/run_stopping.sh dev|test OUT      (about 15 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
set_name=${1:?dev or test}; out=${2:?output directory}
bin=${BUILD:-build}
mkdir -p "$out"
data=build/cgal-data/meshes; generated=build/generated; punet=../shared/data/punet15
# The meshes: run benchmark/run_accuracy.sh once first, which unpacks and generates them.
case "$set_name" in
  dev) shapes="$(ls $punet/*.off) $data/anchor.off $data/armadillo.off $data/cross.off $(for m in plate_t05 shell_t03 shell_t08 tube relief cube; do echo $generated/$m.off; done)" ;;
  test) shapes="$(for m in bunny00 boeing couplingdown dragknob femur hand helmet knot1 nefertiti pinion rotor triceratops; do echo $data/$m.off; done) $(for m in plate_t02 plate_t10 shell_t05 pipe_t05 perforated; do echo $generated/$m.off; done)" ;;
  *) echo "run_stopping.sh: the set is dev or test" >&2; exit 2 ;;
esac
{
  echo "command: BUILD=$bin bash benchmark/run_stopping.sh $set_name $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- include benchmark/trace_iterations.cpp 2>/dev/null || echo ' (with uncommitted changes)')"
  echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
} > "$out/run.txt"
csv="$out/trace.csv"
: > "$csv"
for mesh in $shapes; do
  [ -f "$mesh" ] || { echo "run_stopping.sh: $mesh is missing (run benchmark/run_accuracy.sh $set_name first)" >&2; exit 1; }
  for noise in 0.01 0.02 0.03 -0.3; do
    echo "== $(basename "$mesh" .off) noise=$noise" >&2
    TRACE_SURE=0.1 "$bin/benchmark/trace_iterations" "$mesh" "$(basename "$mesh" .off)" 10000 "$noise" 1 0 10 "$csv"
  done
done
python3 benchmark/replay_stopping.py "$csv" "benchmark/results/$set_name/rivals_10k.csv" | tee "$out/table.txt"
