#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The test set's tables at N = 10K: the rivals' rows (cached: they do not depend on the package),
# the package's defaults, then the tuned-target tables. From the repository's root, after
# bash scripts/setup.sh --all (PCL: apt-get install libpcl-dev, for the MLS rival).
set -euo pipefail
cd "$(dirname "$0")/../../.."
out=${1:-build/runs/test_10k}
RIVALS_ONLY=1 SIZES=10000 bash benchmark/run_accuracy.sh test "$out/rivals"
SIZES=10000 PACKAGE_ONLY=defaults bash benchmark/run_accuracy.sh test "$out/defaults"
cp "$out/rivals/results.csv" benchmark/results/test/rivals_10k.csv
cp "$out/defaults/results.csv" benchmark/results/test/defaults_10k.csv
python3 benchmark/summarize.py --tuned benchmark/results/test/rivals_10k.csv benchmark/results/test/defaults_10k.csv "$out/tables"
cp "$out/tables/tables.md" benchmark/results/test/tables_10k.md
