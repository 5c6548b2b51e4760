#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the tests and the programs they run with AddressSanitizer and UndefinedBehaviorSanitizer
# (NLD_SANITIZE=ON, -O1 -g1) in build-asan and runs every test through CTest but those tagged
# [slow] (test/CMakeLists.txt); any
# sanitizer report fails its test.
#   bash scripts/sanitize.sh [extra ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
start=$(date +%s)
cmake -S . -B build-asan -DNLD_SANITIZE=ON -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" \
  -DNLD_BUILD_TESTS=ON -DNLD_BUILD_EXAMPLES=ON -DNLD_BUILD_BENCHMARKS=OFF > /dev/null
# The tests and the command line that cli_test runs (test/CMakeLists.txt), in parallel.
cmake --build build-asan -j2 --target nld_tests
export_sanitizer_options
ctest --test-dir build-asan --output-on-failure -j2 "$@"
echo "sanitize.sh: every test passed under ASan and UBSan in $(($(date +%s) - start)) s"
