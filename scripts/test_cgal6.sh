#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the tests and the command-line program against CGAL 6 (the header-only tree
# ../shared/cgal-6.1.1, or CGAL6_DIR), warnings as errors, without the benchmark and the other
# examples, runs every test through CTest and prints the time taken.
#   bash scripts/test_cgal6.sh [--sanitize] [extra ctest arguments...]
# --sanitize: the same under AddressSanitizer and UndefinedBehaviorSanitizer (-O1 -g1,
# in build-cgal6-asan; .ci/run's one sanitized build). Without it: Release, in build-cgal6.
# Then, when build-test holds the command line built against Debian's CGAL 5.5, both programs
# denoise the bundled input and their points must agree (the same method whichever CGAL).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
start=$(date +%s)
dir=build-cgal6
flags=(-DCMAKE_BUILD_TYPE=Release)
if [ "${1:-}" = "--sanitize" ]; then
  shift
  dir=build-cgal6-asan
  # -O1 -g1 (line tables for the reports): half the compile time of RelWithDebInfo's -O2 -g.
  flags=(-DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" -DNLD_SANITIZE=ON)
  export_sanitizer_options
fi
cgal6=$(realpath -m "${CGAL6_DIR:-$PWD/../shared/cgal-6.1.1}")
[ -f "$cgal6/CGALConfig.cmake" ] || { echo "test_cgal6.sh: no CGALConfig.cmake in $cgal6 (set CGAL6_DIR)" >&2; exit 1; }
cmake -S . -B "$dir" "${flags[@]}" -DCGAL_DIR="$cgal6" \
  -DNLD_WARNINGS_AS_ERRORS=ON -DNLD_BUILD_BENCHMARKS=OFF > /dev/null
version=$(sed -n 's/^#define CGAL_VERSION \(.*\)$/\1/p' "$cgal6/include/CGAL/version.h")
case "$version" in 6.*) ;; *) echo "test_cgal6.sh: $cgal6 holds CGAL '$version', not 6.x" >&2; exit 1 ;; esac
# The tests and the command line that cli_test runs (test/CMakeLists.txt), in parallel.
cmake --build "$dir" -j2 --target nld_tests
built=$(date +%s)
ctest --test-dir "$dir" --output-on-failure -j2 "$@"
end=$(date +%s)
echo "test_cgal6.sh: every test passed against CGAL $version in $dir: build $((built - start)) s, tests $((end - built)) s"

# The same input through both CGAL versions: the largest coordinate difference, relative to the
# bounding box's diagonal. Not bit for bit: the two CGAL versions' kd-trees and fits may round
# differently; 1e-9 is far below the noise (1e-2) and above double rounding carried over iterations.
cli55=build-test/examples/nonlocal_denoise
if [ -x "$cli55" ]; then
  input=examples/data/fandisk_noisy.xyz
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  "$cli55" "$input" "$tmp/cgal5.xyz" --quiet
  "$dir/examples/nonlocal_denoise" "$input" "$tmp/cgal6.xyz" --quiet
  paste -d' ' "$tmp/cgal5.xyz" "$tmp/cgal6.xyz" | awk '
    function abs(v) { return v < 0 ? -v : v }
    NF == 12 {
      for (c = 1; c <= 3; ++c) {
        d = abs($c - $(c + 6)); if (d > dmax) dmax = d
        if (n == 0 || $c < lo[c]) lo[c] = $c
        if (n == 0 || $c > hi[c]) hi[c] = $c
      }
      ++n; next
    }
    { bad = 1 }
    END {
      diag = sqrt((hi[1]-lo[1])^2 + (hi[2]-lo[2])^2 + (hi[3]-lo[3])^2)
      if (bad || n == 0) { print "test_cgal6.sh: the two outputs differ in shape" > "/dev/stderr"; exit 1 }
      printf "test_cgal6.sh: CGAL 5.5 and CGAL 6 outputs on %d points: largest coordinate difference %.3g of the diagonal\n", n, dmax / diag
      if (dmax > 1e-9 * diag) { print "test_cgal6.sh: the outputs disagree" > "/dev/stderr"; exit 1 }
    }'
else
  echo "test_cgal6.sh: no $cli55 (scripts/setup.sh builds it): the outputs of CGAL 5.5 and 6 are not compared"
fi
