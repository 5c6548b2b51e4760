#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer target test/fuzz/fuzz_nonlocal_denoise.cpp with clang-14 (ASan, UBSan)
# in build-fuzz and runs it for a bounded time, then prints the number of executions.
#   bash scripts/fuzz.sh [seconds (default 60)] [more libFuzzer arguments...]
# The corpus grows in build-fuzz/corpus across runs; a crashing input is saved in
# build-fuzz/artifacts/ (replay: build-fuzz/test/fuzz/fuzz_nonlocal_denoise FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
seconds=${1:-60}
shift || true
case "$seconds" in '' | *[!0-9]*) echo "fuzz.sh: the time must be a whole number of seconds, got '$seconds'" >&2; exit 2 ;; esac

# clang-14 and its libFuzzer runtime (Debian 12: clang-14, libclang-rt-14-dev), installed if missing.
if ! command -v clang++-14 > /dev/null || [ -z "$(ls /usr/lib/llvm-14/lib/clang/14*/lib/linux/libclang_rt.fuzzer-x86_64.a 2> /dev/null)" ]; then
  apt_install clang-14 libclang-rt-14-dev
fi
export CC=clang-14 CXX=clang++-14
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNLD_BUILD_FUZZER=ON \
  -DNLD_BUILD_TESTS=OFF -DNLD_BUILD_EXAMPLES=OFF -DNLD_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build build-fuzz -j2 --target fuzz_nonlocal_denoise

mkdir -p build-fuzz/corpus build-fuzz/artifacts
log=build-fuzz/fuzz.log
status=0
build-fuzz/test/fuzz/fuzz_nonlocal_denoise -max_total_time="$seconds" -timeout=60 -rss_limit_mb=4096 \
  -print_final_stats=1 -artifact_prefix=build-fuzz/artifacts/ "$@" build-fuzz/corpus > "$log" 2>&1 || status=$?

executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
echo "fuzz_nonlocal_denoise: ${executions:-?} executions in ${seconds} s (${speed:-?}/s), corpus $(ls build-fuzz/corpus | wc -l) inputs"
if [ "$status" -ne 0 ]; then
  grep -E "ERROR|fuzz_nonlocal_denoise:|SUMMARY|Test unit written" "$log" | head -n 20 >&2 || true
  echo "fuzz.sh: the fuzzer failed (status $status); full log: $log" >&2
  exit "$status"
fi
echo "no crash; log: $log"
