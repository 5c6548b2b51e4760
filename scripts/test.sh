#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds every target in build-test with warnings as errors and runs every test through CTest.
#   bash scripts/test.sh [extra ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh --all build-test -DNLD_WARNINGS_AS_ERRORS=ON
ctest --test-dir build-test --output-on-failure -j2 "$@"
