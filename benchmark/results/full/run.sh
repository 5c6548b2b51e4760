#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates this directory: the full preset at 10K points, the old defaults' baseline on the
# development shapes (commit, machine and date of the kept run: run.txt; its 0.3|E| package rows
# were rerun once later, as run.txt says). Run from anywhere.
cd "$(dirname "$0")/../../.." && SIZES="10000" bash benchmark/run_accuracy.sh full benchmark/results/full
