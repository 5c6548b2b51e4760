#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Fingerprints the package's output on the quick preset's inputs, to check that a change meant
# to keep the behaviour (a refactor, another CGAL version) writes the same points bit for bit.
#   bash benchmark/check_identical.sh BUILD_DIR OUT.txt
# For the 6 shapes of the quick preset at 10K points and noise 1%, 2%, 3% and 0.3|E| (seed 1,
# the inputs of benchmark/run_accuracy.sh quick), plus two 50K inputs that take the dense-cloud
# paths, runs BUILD_DIR's command-line program with its defaults, with --paper and with
# --iterations 2 --neighbors 40, and writes one line per run: the input, the options and the
# SHA-256 of the output (.xyz, 17 significant digits). Compare two builds with diff.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$1
out=$2
data=${CGAL_DATA:-build/cgal-data}
if [ ! -f "$data/meshes/anchor.off" ]; then
  mkdir -p "$data"
  tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$data" --strip-components=1 \
    data/meshes/anchor.off data/meshes/armadillo.off
fi
punet=../shared/data/punet15
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
: > "$out"
cases=""
for mesh in $punet/fandisk.off $punet/kitten.off $punet/casting.off $punet/chair.off $data/meshes/anchor.off $data/meshes/armadillo.off; do
  for noise in 0.01 0.02 0.03 -0.3; do cases="$cases $mesh:10000:$noise"; done
done
cases="$cases $punet/fandisk.off:50000:0.03 $punet/kitten.off:50000:0.02"
for c in $cases; do
  IFS=: read -r mesh n noise <<< "$c"
  name=$(basename "$mesh" .off)
  input=$tmp/$name-$n-$noise.xyz
  # The accuracy program's noisy input (its package rows only, to a scratch CSV).
  ACCURACY_DUMP=$input NLD_ONLY=1 "$build/benchmark/accuracy" "$mesh" "$name" "$n" "$noise" 1 1 "$tmp/scratch.csv"
  for options in "" "--paper" "--iterations 2 --neighbors 40"; do
    "$build/examples/nonlocal_denoise" "$input" "$tmp/out.xyz" --quiet $options
    echo "$name $n $noise [${options}] $(sha256sum < "$tmp/out.xyz" | cut -c1-16)" >> "$out"
  done
done
echo "check_identical.sh: $(wc -l < "$out") runs fingerprinted in $out"
