#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The noise estimates against the true sigma on the development and test sets, without
# denoising (benchmark/noise_estimates.cpp), at the sizes SIZES (default 10000 50000) and
# noise 1/2/3 % and 0.3|E|; writes OUT/estimates.csv and OUT/table.md.
#   BUILD=DIR bash benchmark/run_noise_estimates.sh OUT
# Needs CGAL's data meshes in build/cgal-data and the generated shapes in build/generated
# (benchmark/run_accuracy.sh makes both).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:?usage: run_noise_estimates.sh OUT}
bin=${BUILD:-build}
mkdir -p "$out"
p=../shared/data/punet15; d=build/cgal-data/meshes; g=build/generated
dev="$(ls $p/*.off) $d/anchor.off $d/armadillo.off $d/cross.off $g/plate_t05.off $g/shell_t03.off $g/shell_t08.off $g/tube.off $g/relief.off $g/cube.off"
test="$(for m in bunny00 boeing couplingdown dragknob femur hand helmet knot1 nefertiti pinion rotor triceratops; do echo $d/$m.off; done) $g/plate_t02.off $g/plate_t10.off $g/shell_t05.off $g/pipe_t05.off $g/perforated.off"
csv="$out/estimates.csv"
echo "set,shape,N,noise_arg,sigma,rho,fine,coarse,call,cyl24_median2,cyl24_short,cyl24_q50,cyl24_q25,cyl24_q10,cyl48_median2,cyl48_short,cyl48_q50,cyl48_q25,cyl48_q10" > "$csv"
for n in ${SIZES:-10000 50000}; do
  for set in dev test; do
    eval meshes=\$$set
    for m in $meshes; do
      for noise in 0.01 0.02 0.03 -0.3; do
        row=$("$bin/benchmark/noise_estimates" "$m" "$(basename "$m" .off)" "$n" "$noise" 1)
        echo "$set,$row" >> "$csv"
      done
    done
  done
done
python3 - "$csv" > "$out/table.md" <<'P'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ['call', 'cyl24_median2', 'cyl24_q10', 'cyl48_median2', 'cyl48_q10']
print('Each cell: the geometric mean over the shapes of max(x, 1/x), x = estimate / true sigma, and the worst x.\n')
print('| set | N | noise | ' + ' | '.join(cols) + ' |')
print('|' + '---|' * (3 + len(cols)))
for n in sorted({r['N'] for r in rows}, key=int):
    for st in ['dev', 'test']:
        for nz in ['-0.3', '0.01', '0.02', '0.03']:
            rs = [r for r in rows if r['set'] == st and r['N'] == n and r['noise_arg'] == nz]
            cells = []
            for c in cols:
                v = [float(r[c]) for r in rs if float(r[c]) > 0]
                if not v: cells.append('-'); continue
                g = math.exp(sum(abs(math.log(x)) for x in v) / len(v))
                w = max(v, key=lambda x: abs(math.log(x)))
                cells.append('%.3f / %.2f' % (g, w))
            print('| %s | %s | %s | %s |' % (st, n, '0.3|E|' if nz == '-0.3' else nz, ' | '.join(cells)))
P
cat "$out/table.md"
