#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Command-line robustness of examples/nonlocal_denoise: every failure (missing, unreadable,
# empty or malformed INPUT, an unsupported extension, unknown option, value out of range, too
# few points, OUTPUT not writable) is one line on stderr and a non-zero exit; INPUT is never
# replaced without --force; OUTPUT appears only complete, an existing OUTPUT survives a failed
# run, and no .partial file is left behind. Non-finite coordinates in a .xyz are read and kept;
# the skipped points are counted by reason; progress is one line per stage in a log, one line
# redrawn in place on a terminal.
#   bash test/cli_test.sh path/to/nonlocal_denoise
set -uo pipefail
[ $# -eq 1 ] || { echo "usage: $0 path/to/nonlocal_denoise" >&2; exit 2; }
bin=$(realpath "$1")
[ -x "$bin" ] || { echo "$0: $bin is not an executable" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"

failures=0
checks=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
no_partial() { [ -z "$(find . -name '*.partial*' -print -quit)" ]; }

# expect_failure NAME STATUS SUBSTRING ARGS...: the run exits with STATUS (or any non-zero
# status if STATUS is "nonzero"), writes exactly one line on stderr, starting with the
# program's name and containing SUBSTRING, creates no out.* file and leaves no .partial file.
expect_failure() {
  local name=$1 status=$2 substring=$3
  shift 3
  checks=$((checks + 1))
  rm -f out.xyz out.ply
  "$bin" "$@" > stdout.txt 2> stderr.txt
  local rc=$?
  local lines
  lines=$(wc -l < stderr.txt)
  if [ "$rc" -eq 0 ]; then fail "$name: exit status 0"; return; fi
  if [ "$status" != nonzero ] && [ "$rc" -ne "$status" ]; then fail "$name: exit status $rc, expected $status"; fi
  if [ "$lines" -ne 1 ] || [ "$(tr -d '\n' < stderr.txt | wc -c)" -ne "$(head -n 1 stderr.txt | tr -d '\n' | wc -c)" ]; then
    fail "$name: $lines lines on stderr:"; cat -A stderr.txt
  elif ! grep -q "^nonlocal_denoise: .*$substring" stderr.txt; then
    fail "$name: stderr lacks '$substring': $(cat stderr.txt)"
  elif grep -q $'\r' stderr.txt; then
    fail "$name: progress on stderr: $(cat -A stderr.txt)"
  fi
  [ -e out.xyz ] || [ -e out.ply ] && fail "$name: an output file was created"
  no_partial || fail "$name: a .partial file was left: $(find . -name '*.partial*')"
}

# A small noisy sphere (400 points) and a set too small for a 24-neighborhood.
awk 'BEGIN { srand(1); n = 400; for(i = 0; i < n; i++) { z = 1 - 2 * (i + 0.5) / n; s = sqrt(1 - z * z); t = 2.399963229728653 * i;
             printf "%.17g %.17g %.17g\n", s * cos(t) + 0.02 * (rand() - 0.5), s * sin(t) + 0.02 * (rand() - 0.5), z } }' > sphere.xyz
head -n 10 sphere.xyz > ten.xyz
cp sphere.xyz sphere.orig

# INPUT that cannot be read.
expect_failure "missing file" 1 "no such file" missing.xyz out.xyz
mkdir unreadable.xyz # tests run as root, to whom chmod 000 means nothing: a directory
expect_failure "unreadable (a directory)" 1 "not a regular file" unreadable.xyz out.xyz
if [ "$(id -u)" -ne 0 ]; then
  cp sphere.xyz locked.xyz && chmod 000 locked.xyz
  expect_failure "unreadable (mode 000)" 1 "ermission denied" locked.xyz out.xyz
fi
: > empty.xyz
: > empty.ply
expect_failure "empty .xyz" 1 "holds no points" empty.xyz out.xyz
expect_failure "empty .ply" 1 "holds no points" empty.ply out.xyz
printf 'hello world\nthis is not a point set\n' > garbage.xyz
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n\001\002\003\n' > garbage.ply
printf 'OFF\n3 zero 0\n1 2 3\n' > garbage.off
printf '1 2 3\n4 5\n' > truncated.xyz
head -c 3000 /dev/urandom > random.xyz
expect_failure "malformed .xyz" 1 "cannot read points from garbage.xyz" garbage.xyz out.xyz
expect_failure "malformed .ply" 1 "cannot read points from garbage.ply" garbage.ply out.xyz
expect_failure "malformed .off" 1 "cannot read points from garbage.off" garbage.off out.xyz
expect_failure "truncated .xyz" 1 "cannot read points from truncated.xyz" truncated.xyz out.xyz
expect_failure "random bytes" 1 "random.xyz" random.xyz out.xyz
cp sphere.xyz sphere.txt
expect_failure "unknown extension" 1 "cannot read points from sphere.txt: unsupported extension '.txt' (supported: .xyz, .pwn, .off, .ply)" sphere.txt out.xyz
for ext in pts obj; do
  cp sphere.xyz "sphere.$ext"
  expect_failure "unsupported extension .$ext" 1 "unsupported extension '.$ext' (supported: .xyz, .pwn, .off, .ply)" "sphere.$ext" out.xyz
done

# Usage errors: exit status 2, found before INPUT is read (here INPUT does not even exist).
expect_failure "unknown option" 2 "unknown option --frobnicate" sphere.xyz out.xyz --frobnicate
expect_failure "missing value" 2 "expects a value" sphere.xyz out.xyz --iterations
expect_failure "not a number" 2 "expects a number" sphere.xyz out.xyz --iterations three
expect_failure "even grid size" 2 "grid_size" missing.xyz out.xyz --grid-size 4
expect_failure "grid size too large" 2 "grid_size" sphere.xyz out.xyz --grid-size 65
expect_failure "too few neighbors" 2 "number_of_neighbors" sphere.xyz out.xyz --neighbors 5
expect_failure "negative iterations" 2 "number_of_iterations" sphere.xyz out.xyz --iterations -1
expect_failure "fractional iterations" 2 "number_of_iterations" sphere.xyz out.xyz --iterations 1.5
expect_failure "three rotations" 2 "grid_rotations" sphere.xyz out.xyz --grid-rotations 3
expect_failure "negative bandwidth" 2 "similarity_bandwidth" sphere.xyz out.xyz --bandwidth -1
expect_failure "negative noise" 2 "noise_standard_deviation" sphere.xyz out.xyz --noise -0.01
expect_failure "negative cell" 2 "grid_cell_size" sphere.xyz out.xyz --grid-cell -0.5
expect_failure "no INPUT" 2 "expects INPUT" --quiet
expect_failure "bad OUTPUT extension" 2 "OUTPUT must end in" sphere.xyz out.obj
expect_failure "too few points" 2 "needs at least 25" ten.xyz out.xyz

# OUTPUT that cannot be written: found before the work.
expect_failure "no such OUTPUT directory" 1 "no directory" sphere.xyz nowhere/out.xyz
mkdir dir.xyz
expect_failure "OUTPUT is a directory" 1 "is a directory" sphere.xyz dir.xyz

# A write that fails half-way (file size limit; SIGXFSZ ignored, so write() fails with EFBIG):
# no OUTPUT, no .partial file.
checks=$((checks + 1))
( trap '' XFSZ; ulimit -f 1; "$bin" sphere.xyz out.xyz --quiet > stdout.txt 2> stderr.txt )
rc=$?
[ "$rc" -ne 0 ] || fail "failed write: exit status 0"
[ "$(wc -l < stderr.txt)" -eq 1 ] && grep -q "^nonlocal_denoise: cannot write out.xyz" stderr.txt \
  || { fail "failed write: stderr:"; cat -A stderr.txt; }
[ ! -e out.xyz ] || fail "failed write: out.xyz exists"
no_partial || fail "failed write: a .partial file was left"

# An existing OUTPUT survives a failed run.
checks=$((checks + 1))
echo "previous result" > kept.xyz
"$bin" sphere.xyz kept.xyz --grid-size 4 > /dev/null 2>&1 && fail "kept: exit status 0"
"$bin" garbage.xyz kept.xyz > /dev/null 2>&1 && fail "kept: exit status 0"
[ "$(cat kept.xyz)" = "previous result" ] || fail "a failed run changed an existing OUTPUT"

# INPUT is never replaced without --force, however OUTPUT names it.
ln sphere.xyz hardlink.xyz
ln -s sphere.xyz symlink.xyz
for same in sphere.xyz ./sphere.xyz "$work/sphere.xyz" hardlink.xyz symlink.xyz; do
  checks=$((checks + 1))
  "$bin" sphere.xyz "$same" > stdout.txt 2> stderr.txt
  rc=$?
  [ "$rc" -eq 2 ] || fail "OUTPUT $same: exit status $rc, expected 2"
  [ "$(wc -l < stderr.txt)" -eq 1 ] && grep -q "pass --force" stderr.txt || { fail "OUTPUT $same: stderr:"; cat stderr.txt; }
  cmp -s sphere.xyz sphere.orig || fail "INPUT was changed through OUTPUT $same"
done
rm hardlink.xyz symlink.xyz

# Success: OUTPUT complete, nothing else left; with --force INPUT is replaced, by a complete file.
checks=$((checks + 1))
if "$bin" sphere.xyz out.ply --properties --quiet > stdout.txt 2> stderr.txt; then
  grep -q "property double mean_curvature" out.ply || fail "out.ply lacks the mean_curvature property"
  [ "$(grep -c . stderr.txt)" -eq 0 ] || { fail "a quiet success wrote on stderr:"; cat stderr.txt; }
else
  fail "denoising sphere.xyz failed: $(cat stderr.txt)"
fi
no_partial || fail "success: a .partial file was left"
checks=$((checks + 1))
if "$bin" sphere.xyz sphere.xyz --force --quiet > /dev/null 2> stderr.txt; then
  cmp -s sphere.xyz sphere.orig && fail "--force did not replace INPUT"
  [ "$(wc -l < sphere.xyz)" -eq 400 ] || fail "--force: INPUT replaced by $(wc -l < sphere.xyz) lines, not 400"
else
  fail "--force failed: $(cat stderr.txt)"
fi
no_partial || fail "--force: a .partial file was left"

# Non-finite coordinates in a .xyz (CGAL's reader rejects them): read, skipped, written back as
# they were, and counted.
checks=$((checks + 1))
{ cat sphere.xyz; echo "nan 0 0"; echo "1 inf 2"; echo "-inf -nan 3"; } > nan.xyz
if "$bin" nan.xyz out.xyz > stdout.txt 2> stderr.txt; then
  [ "$(wc -l < out.xyz)" -eq 403 ] || fail "nan.xyz: $(wc -l < out.xyz) lines written, not 403"
  [ "$(tail -n 3 out.xyz | awk '{ print $1, $2, $3 }' | tr '\n' ';')" = "nan 0 0;1 inf 2;-inf -nan 3;" ] \
    || fail "nan.xyz: the non-finite points were not written back as they were: $(tail -n 3 out.xyz | tr '\n' ';')"
  grep -q "403 points, 3 with non-finite coordinates" stdout.txt || { fail "nan.xyz: no count of the non-finite points:"; cat stdout.txt; }
  grep -q "3 skipped (3 with non-finite coordinates)" stdout.txt || { fail "nan.xyz: skipped points not explained:"; cat stdout.txt; }
else
  fail "nan.xyz: exit status $?: $(cat stderr.txt)"
fi

# The skipped points by reason: zero given normals (with --oriented-normals) and coincident points.
checks=$((checks + 1))
awk '{ x = $1; y = $2; z = $3; n = sqrt(x * x + y * y + z * z); if(NR % 50 == 0) print x, y, z, 0, 0, 0; else print x, y, z, x / n, y / n, z / n }' sphere.xyz > oriented.xyz
for i in $(seq 30); do echo "5 5 5 0 0 1"; done >> oriented.xyz
echo "nan 1 1 0 0 1" >> oriented.xyz
if "$bin" oriented.xyz out.xyz --oriented-normals --neighbors 24 > stdout.txt 2> stderr.txt; then
  grep -q "431 points, 39 skipped (1 with non-finite coordinates, 8 with a zero or non-finite given normal, 30 where no surface could be fitted" stdout.txt \
    || { fail "oriented.xyz: skipped points not explained by reason:"; cat stdout.txt; }
else
  fail "oriented.xyz: exit status $?: $(cat stderr.txt)"
fi

# Progress in a log (stderr not a terminal): one line per stage, in order, each ended, no \r;
# the mean shift only where the clusters are made (--clusters).
for clusters in "" --clusters; do
  checks=$((checks + 1))
  if "$bin" sphere.xyz out.xyz $clusters > stdout.txt 2> stderr.txt; then
    stages=$(sed -n 's/^nonlocal_denoise: \([a-z ]*\) ([0-9]*%, [0-9]*:[0-9][0-9] elapsed)$/\1/p' stderr.txt | tr '\n' ';')
    expected="neighbors;normals;first jets;${clusters:+mean shift;}iterations;final normals;"
    [ "$stages" = "$expected" ] || { fail "progress in a log ($clusters): stages '$stages':"; cat -A stderr.txt; }
    [ "$(grep -c . stderr.txt)" -eq $([ -n "$clusters" ] && echo 6 || echo 5) ] \
      || { fail "progress in a log ($clusters): not one line per stage:"; cat -A stderr.txt; }
    grep -q $'\r' stderr.txt && fail "progress in a log: a carriage return: $(cat -A stderr.txt)"
    [ -z "$(tail -c 1 stderr.txt)" ] || fail "progress in a log: the last line is not ended"
  else
    fail "progress in a log ($clusters): exit status $?: $(cat stderr.txt)"
  fi
done

# Progress on a terminal (script(1) gives the program a pseudo-terminal): one line redrawn
# in place, with the stage, percent, elapsed and remaining time, cleared at the end.
if command -v script > /dev/null; then
  checks=$((checks + 1))
  script -qec "'$bin' sphere.xyz out.xyz > /dev/null" /dev/null > terminal.txt 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || fail "progress on a terminal: exit status $rc"
  grep -q $'\r\033\[Knonlocal_denoise: iterations [0-9]*%, elapsed [0-9]*:[0-9][0-9], remaining ~[0-9]*:[0-9][0-9]' terminal.txt \
    || { fail "progress on a terminal: no line redrawn in place:"; cat -A terminal.txt | head -c 600; }
  [ "$(tr -cd '\n' < terminal.txt | wc -c)" -le 1 ] || { fail "progress on a terminal: more than one line:"; cat -A terminal.txt | head -c 600; }
  [ "$(tr -d '\n' < terminal.txt | tail -c 4 | od -An -c | tr -d ' ')" = '\r033[K' ] \
    || fail "progress on a terminal: the line is not cleared at the end: $(tail -c 40 terminal.txt | cat -A)"
else
  echo "cli_test: script(1) not found, progress on a terminal not checked"
fi

if [ "$failures" -ne 0 ]; then
  echo "cli_test: $failures of $checks checks failed"
  exit 1
fi
echo "cli_test: all $checks checks passed"
