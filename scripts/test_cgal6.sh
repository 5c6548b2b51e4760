#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the tests and the command-line program against CGAL 6 (the header-only tree
# ../shared/cgal-6.1.1, or CGAL6_DIR) in build-cgal6, warnings as errors, without the
# benchmark and the other examples, runs every test through CTest and prints the time taken.
#   bash scripts/test_cgal6.sh [extra ctest arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
cgal6=$(realpath -m "${CGAL6_DIR:-$PWD/../shared/cgal-6.1.1}")
[ -f "$cgal6/CGALConfig.cmake" ] || { echo "test_cgal6.sh: no CGALConfig.cmake in $cgal6 (set CGAL6_DIR)" >&2; exit 1; }
cmake -S . -B build-cgal6 -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal6" \
  -DNLD_WARNINGS_AS_ERRORS=ON -DNLD_BUILD_BENCHMARKS=OFF > /dev/null
version=$(sed -n 's/^#define CGAL_VERSION \(.*\)$/\1/p' "$cgal6/include/CGAL/version.h")
case "$version" in 6.*) ;; *) echo "test_cgal6.sh: $cgal6 holds CGAL '$version', not 6.x" >&2; exit 1 ;; esac
# The tests and the command line that cli_test runs (test/CMakeLists.txt), in parallel.
cmake --build build-cgal6 -j2 --target nld_tests
built=$(date +%s)
ctest --test-dir build-cgal6 --output-on-failure -j2 "$@"
end=$(date +%s)
echo "test_cgal6.sh: every test passed against CGAL $version: build $((built - start)) s, tests $((end - built)) s"
