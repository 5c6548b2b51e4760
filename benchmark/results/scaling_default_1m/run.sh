#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates this directory: the default call against CGAL's bilateral smoothing at 1M points on
# three shapes (armadillo, a CAD part, a smooth organic one) at 1% noise (issue 21's 1M target).
# Run from anywhere on a quiet machine; needs CGAL's data meshes in build/cgal-data (benchmark/run_accuracy.sh unpacks them).
cd "$(dirname "$0")/../../.." && MESHES="build/cgal-data/meshes/armadillo.off ../shared/data/punet15/fandisk.off ../shared/data/punet15/kitten.off" \
  NOISES="0.01" METHODS="none nld-auto bilateral" bash benchmark/run_scaling.sh "1000000" benchmark/results/scaling_default_1m
