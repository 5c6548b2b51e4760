#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates this directory: the default call against CGAL's smoothers at 200K points on three
# shapes (armadillo, a CAD part, a smooth organic one) at 1% and 2% noise (issue 21's headline).
# Run from anywhere; needs CGAL's data meshes in build/cgal-data (benchmark/run_accuracy.sh unpacks them).
cd "$(dirname "$0")/../../.." && MESHES="build/cgal-data/meshes/armadillo.off ../shared/data/punet15/fandisk.off ../shared/data/punet15/kitten.off" \
  NOISES="0.01 0.02" METHODS="none nld-auto nld-auto-seq bilateral jet" bash benchmark/run_scaling.sh "200000" benchmark/results/scaling_default
