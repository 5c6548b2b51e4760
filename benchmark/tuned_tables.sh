#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# A set's tables at N = 10K into benchmark/results/SET: the rivals' rows (they do not depend on
# the package), the package's defaults, then the tuned-target tables (summarize.py --tuned).
#   bash benchmark/tuned_tables.sh dev|test [WORK_DIR]
# After bash scripts/setup.sh --all (PCL: apt-get install libpcl-dev, for the MLS rival).
set -euo pipefail
cd "$(dirname "$0")/.."
set=$1
out=${2:-build/runs/${set}_10k}
RIVALS_ONLY=1 SIZES=10000 bash benchmark/run_accuracy.sh "$set" "$out/rivals"
SIZES=10000 PACKAGE_ONLY=defaults bash benchmark/run_accuracy.sh "$set" "$out/defaults"
cp "$out/rivals/results.csv" "benchmark/results/$set/rivals_10k.csv"
cp "$out/defaults/results.csv" "benchmark/results/$set/defaults_10k.csv"
python3 benchmark/summarize.py --tuned "benchmark/results/$set/rivals_10k.csv" "benchmark/results/$set/defaults_10k.csv" "$out/tables"
cp "$out/tables/tables.md" "benchmark/results/$set/tables_10k.md"
