#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The tiled path of the command line (--tiles, --max-memory) and, if built, its MPI program:
# every point written; a truncated INPUT and a disk that fills up (ulimit -f) are a one-line
# error with no OUTPUT, no .partial file and no OUTPUT.tiles/ left, INPUT untouched, and so is
# a kill (SIGTERM) and, with MPI, a rank that is killed; an
# OUTPUT.tiles/ that exists is refused and kept; --oriented-normals without normals is a
# usage error; and
# `mpirun -np 2 nonlocal_denoise_mpi` writes the single-process tiled output bit for bit.
#   bash test/tiled_cli_test.sh path/to/nonlocal_denoise path/to/data.xyz [path/to/nonlocal_denoise_mpi]
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: $0 nonlocal_denoise data.xyz [nonlocal_denoise_mpi]" >&2; exit 2; }
bin=$(realpath "$1")
data=$(realpath "$2")
mpi=${3:+$(realpath "$3")}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
leftovers() { find . -name '*.partial*' -o -name '*.tiles' | head -n 1; }

head -n 6000 "$data" > in.xyz
sum_before=$(md5sum in.xyz)

# 4 tiles, every point written (x y z nx ny nz), unit normals.
if ! "$bin" in.xyz out.xyz --tiles 4 --iterations 2 --quiet 2> err.txt; then fail "--tiles 4: $(cat err.txt)"; fi
[ "$(wc -l < out.xyz)" -eq 6000 ] || fail "--tiles 4 wrote $(wc -l < out.xyz) of 6000 points"
awk 'NF != 6 || ($4*$4+$5*$5+$6*$6 - 1)^2 > 1e-8 { bad++ } END { exit bad > 0 }' out.xyz || fail "--tiles 4: a line is not x y z and a unit normal"
[ -z "$(leftovers)" ] || fail "--tiles 4 left $(leftovers)"

# A truncated INPUT: one line on stderr, status 1, nothing left.
head -c 150000 in.xyz > cut.xyz
printf '0.5 0.25' >> cut.xyz
"$bin" cut.xyz cut_out.xyz --tiles 4 --quiet 2> err.txt
rc=$?
[ "$rc" -eq 1 ] || fail "truncated INPUT: exit status $rc"
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "cut.xyz" err.txt || { fail "truncated INPUT: stderr"; cat err.txt; }
[ ! -e cut_out.xyz ] || fail "truncated INPUT: OUTPUT written"
[ -z "$(leftovers)" ] || fail "truncated INPUT left $(leftovers)"

# A disk that fills up: the files may grow to 200 KB (the temporary files do not fit).
(ulimit -f 200; "$bin" in.xyz full.xyz --tiles 4 --quiet 2> err.txt)
rc=$?
[ "$rc" -eq 1 ] || fail "ulimit -f: exit status $rc"
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "cannot write" err.txt || { fail "ulimit -f: stderr"; cat err.txt; }
[ ! -e full.xyz ] || fail "ulimit -f: OUTPUT written"
[ -z "$(leftovers)" ] || fail "ulimit -f left $(leftovers)"
[ "$(md5sum in.xyz)" = "$sum_before" ] || fail "INPUT changed"

# An OUTPUT.tiles/ that exists is another run's: refused, left as it is.
mkdir -p busy.xyz.tiles && echo keep > busy.xyz.tiles/precious
"$bin" in.xyz busy.xyz --tiles 4 --quiet 2> err.txt
rc=$?
[ "$rc" -eq 1 ] && grep -q "exists" err.txt || fail "existing OUTPUT.tiles: status $rc, $(cat err.txt)"
[ -f busy.xyz.tiles/precious ] || fail "existing OUTPUT.tiles: its file was removed"
rm -rf busy.xyz.tiles

# --oriented-normals on points without normals: a usage error.
"$bin" in.xyz on.xyz --tiles 4 --oriented-normals --quiet 2> err.txt
rc=$?
[ "$rc" -eq 2 ] && grep -q "no normals" err.txt || fail "--oriented-normals without normals: status $rc, $(cat err.txt)"
[ -z "$(leftovers)" ] || fail "--oriented-normals without normals left $(leftovers)"

# Stopped (kill) while it works: status 143, one line, no OUTPUT, nothing left. (Not SIGINT:
# a background job of a non-interactive shell is started with it ignored, and keeps it so.)
# wait_for PATH: until PATH exists (at most 60 s).
wait_for() { for _ in $(seq 600); do [ -e "$1" ] && return 0; sleep 0.1; done; return 1; }
"$bin" "$data" int.xyz --tiles 4 --sequential --quiet 2> err.txt &
pid=$!
wait_for int.xyz.tiles || fail "interrupted: int.xyz.tiles/ never made"
kill -TERM "$pid"
wait "$pid"
rc=$?
[ "$rc" -eq 143 ] || fail "interrupted: exit status $rc"
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "stopped by signal 15" err.txt || { fail "interrupted: stderr"; cat err.txt; }
[ ! -e int.xyz ] || fail "interrupted: OUTPUT written"
[ -z "$(leftovers)" ] || fail "interrupted: left $(leftovers)"

if [ -n "$mpi" ]; then
  run_mpi() { mpirun --oversubscribe --allow-run-as-root -np 2 "$mpi" "$@"; }
  if ! run_mpi in.xyz mpi.xyz --tiles 4 --iterations 2 --quiet 2> err.txt; then fail "mpirun -np 2: $(cat err.txt)"; fi
  cmp -s out.xyz mpi.xyz || fail "mpirun -np 2: the output differs from the single-process tiled run"
  [ -z "$(leftovers)" ] || fail "mpirun -np 2 left $(leftovers)"
  run_mpi cut.xyz mpi_cut.xyz --tiles 4 --quiet > /dev/null 2> err.txt
  rc=$?
  [ "$rc" -ne 0 ] || fail "mpirun, truncated INPUT: exit status 0"
  grep -q "cut.xyz" err.txt || { fail "mpirun, truncated INPUT: stderr"; cat err.txt; }
  [ ! -e mpi_cut.xyz ] || fail "mpirun, truncated INPUT: OUTPUT written"
  [ -z "$(leftovers)" ] || fail "mpirun, truncated INPUT left $(leftovers)"
  # A rank that dies (killed) while the job works: mpirun stops the other one, which removes
  # what the run made; no OUTPUT, one line of the program's own, INPUT untouched.
  for rank in 1 0; do
    run_mpi "$data" dead.xyz --tiles 4 --sequential --quiet > /dev/null 2> err.txt &
    job=$!
    # The job file: rank 0 prepared it, every rank knows the directory is this run's.
    wait_for dead.xyz.tiles/job || fail "rank $rank killed: dead.xyz.tiles/job never made"
    killed=0
    for p in $(pgrep -f -- "$mpi $data dead.xyz"); do
      if tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then kill -9 "$p" && killed=1; fi
    done
    wait "$job"
    rc=$?
    [ "$killed" -eq 1 ] || fail "rank $rank killed: no such process"
    [ "$rc" -ne 0 ] || fail "rank $rank killed: exit status 0"
    [ "$(grep -c '^nonlocal_denoise:' err.txt)" -eq 1 ] && grep -q "stopped by signal" err.txt || { fail "rank $rank killed: stderr"; cat err.txt; }
    [ ! -e dead.xyz ] || fail "rank $rank killed: OUTPUT written"
    [ -z "$(leftovers)" ] || fail "rank $rank killed: left $(leftovers)"
  done
  [ "$(md5sum in.xyz)" = "$sum_before" ] || fail "INPUT changed"
fi

if [ "$failures" -gt 0 ]; then echo "$failures failure(s)"; exit 1; fi
echo "tiled command line: all checks passed${mpi:+ (with MPI)}"
