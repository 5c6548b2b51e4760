#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Replays stopping rules for the number of iterations on the iteration ablation.

    python3 benchmark/replay_iterations.py TRACE.csv [MORE.csv ...]

TRACE.csv comes from benchmark/run_iterations.sh: per shape and noise level, the rows
"NLD k=0 it=t" (t = 1..12: NLD with its defaults but t iterations) give the mean
point-to-mesh error (p2m) and the mean displacement from the noisy input after t
iterations; the row with est=1 gives the noise estimates: sK (jets on K neighbors, rK its
rho) and cK (K neighbors among the ~4096 points of the noise sample: the coarse scale).
A discrepancy rule stops at the first t where the mean displacement reaches tau * sigma,
or grows by less than 0.02 sigma, at most 10 (the pipeline watches ~4096 points instead of
all: with tau 0.7 and the true sigma, the replay's p2m matched the "sigma given" rows of the
committed trace.csv, made with tau 0.7, within 1e-3 on 69 of 72 cases). Prints the
mean p2m (x 1e-4) per noise level over all shapes and over the quick preset's six.
"""
import collections
import csv
import re
import statistics
import sys

LEVELS = ['0.01', '0.02', '0.03', '-0.3']
QUICK = {'fandisk', 'kitten', 'casting', 'chair', 'anchor', 'armadillo'}

rows = collections.defaultdict(dict)  # (shape, level) -> t -> (p2m, mean displacement)
info = collections.defaultdict(dict)  # (shape, level) -> sigma, sK, rK, cK
for path in sys.argv[1:]:
    for r in csv.reader(open(path)):
        if r[0] == 'shape' or not r[4].startswith('NLD k=0 it='):
            continue
        case = (r[0], r[2])
        t = int(r[4].split('it=')[1].split()[0])
        rows[case][t] = (float(r[8]), float(r[11]) * 1e-4)
        info[case]['sigma'] = float(r[3])
        for key, value in re.findall(r'\b([src]\d+)=([\d.e+-]+)', r[5]):
            info[case][key] = float(value)
cases = sorted(c for c in rows if len(rows[c]) >= 10 and 'c64' in info[c])


def discrepancy(case, sigma, tau=0.75, plateau=0.02, cap=10):
    before = 0.
    for t in range(1, cap + 1):
        moved = rows[case][t][1]
        if moved >= tau * sigma or (t > 1 and moved - before < plateau * sigma):
            return t
        before = moved
    return cap


def show(name, count):
    out = []
    for keep in (lambda c: True, lambda c: c[0] in QUICK):
        cells = []
        for level in LEVELS:
            sel = [c for c in cases if c[1] == level and keep(c)]
            cells.append('%.3f' % statistics.mean(rows[c][count(c)][0] for c in sel) if sel else '-')
        out.append(' / '.join(cells))
    print('%-44s %s   | quick six: %s' % (name, out[0], out[1]))


print('%d cases; mean p2m x 1e-4 at 1%% / 2%% / 3%% / 0.3|E|, all shapes | the quick preset\'s six' % len(cases))
show('best count per case (<= 10)', lambda c: min(range(1, 11), key=lambda t: rows[c][t][0]))
for fixed in (1, 3, 6):
    show('%d iterations' % fixed, lambda c, f=fixed: f)
show('previous default: 1 if rho < 0.09 else 3', lambda c: 1 if info[c]['r24'] < 0.09 else 3)
for tau in (0.7, 0.75, 0.8):
    show('true sigma, tau %.2f' % tau, lambda c, tau=tau: discrepancy(c, info[c]['sigma'], tau))
for key in ('s24', 's96', 's160', 'c64', 'c96'):
    show('sigma-hat %s, tau 0.75' % key, lambda c, key=key: discrepancy(c, info[c][key]))
for coarse in ('c64', 'c96', 's160'):
    for rr in (0.17, 0.19):
        show('1 if rho<0.09; s24 if rho<%.2f; else %s' % (rr, coarse),
             lambda c, coarse=coarse, rr=rr: 1 if info[c]['r24'] < 0.09 else discrepancy(
                 c, info[c]['s24'] if info[c]['r24'] < rr else info[c][coarse]))
# The default since: below rho 0.19 the coarse sigma-hat if it is within `gamma` times the
# 24-neighbor one divided by fine_noise_share(rho) (internal/noise.h; benchmark/run_saturation.sh).
SHARE = [(0.042, 0.930), (0.082, 0.925), (0.117, 0.895), (0.132, 0.873), (0.146, 0.855),
         (0.156, 0.817), (0.167, 0.797), (0.183, 0.742), (0.201, 0.673), (0.216, 0.575)]


def share(rho):
    if rho <= SHARE[0][0]:
        return SHARE[0][1]
    for (a, fa), (b, fb) in zip(SHARE, SHARE[1:]):
        if rho <= b:
            return fa + (fb - fa) * (rho - a) / (b - a)
    return SHARE[-1][1]


def consistent(c, gamma):
    i = info[c]
    if i['r24'] >= 0.19:
        return i['c64']
    return i['c64'] if i['c64'] <= gamma * i['s24'] / share(i['r24']) else i['s24']


for gamma in (1.1, 1.2, 1.3, 1.4):
    show('1 if rho<0.09; coarse if consistent (%.1f)' % gamma,
         lambda c, gamma=gamma: 1 if info[c]['r24'] < 0.09 else discrepancy(c, consistent(c, gamma)))
print()
print('sigma-hat / sigma per case (sorted by rho of 24 neighbors), best count, count with the true sigma:')
for c in sorted(cases, key=lambda c: info[c]['r24']):
    i = info[c]
    best = min(range(1, 11), key=lambda t: rows[c][t][0])
    print('%-13s %5s r24=%.3f s24=%.2f s96=%.2f s160=%.2f c64=%.2f c96=%.2f best=%2d true=%2d moved at best=%.2f sigma' % (
        c[0], c[1], i['r24'], i['s24'] / i['sigma'], i['s96'] / i['sigma'], i['s160'] / i['sigma'],
        i['c64'] / i['sigma'], i['c96'] / i['sigma'], best, discrepancy(c, i['sigma']), rows[c][best][1] / i['sigma']))
