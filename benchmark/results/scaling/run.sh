#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates this directory (commit, machine and date of the kept run: run.txt;
# auto_1m_grouped_stopping.csv is a later single pair of runs, described there). Run from anywhere.
cd "$(dirname "$0")/../../.." && bash benchmark/run_scaling.sh "10000 100000 1000000" benchmark/results/scaling
