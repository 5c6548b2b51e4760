#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Replays stopping rules on the traces of benchmark/run_stopping.sh.

    python3 benchmark/replay_stopping.py TRACE.csv RIVALS.csv [--cases]

For each noise level: the mean p2m of the iteration count each rule picks, over that of the
best count per case (the oracle, from the traces' p2m) and over the per-shape tuned best rival
(RIVALS.csv: benchmark/results/SET/rivals_10k.csv), the worst shape's ratio to its rival and the
mean count. The traces run with step 1 and the default call's k; "defaults" is the default
call itself (its own rule, step and count). sigma-hat is the default call's noise estimate.
"""
import collections
import csv
import sys

rows = collections.defaultdict(dict)
default = {}
for r in csv.reader(open(sys.argv[1])):
    key, it = (r[0], r[2]), int(r[5])
    if it == -1:
        default[key] = dict(p=float(r[6]), its=int(r[7]), s=float(r[8]))
    elif it > 0 and len(r) >= 15:
        rows[key][it] = dict(p=float(r[6]), m3=float(r[11]), med=float(r[10]), R=float(r[12]), D=float(r[13]))
best = {}
for r in csv.DictReader(open(sys.argv[2])):
    if r['method'].startswith(('CGAL', 'PCL')):
        k, v = (r['shape'], r['noise_arg']), float(r['p2m_1e4'])
        best[k] = min(v, best.get(k, v))


def sure(x, s):  # SURE / sigma^2 with sigma = s * the true one
    return x['R'] - s * s + 2 * s * s * x['D']


def first_min(tr, f):  # stop at the first count whose successor scores worse
    for t in range(2, max(tr) + 1):
        if f(tr[t]) > f(tr[t - 1]):
            return t - 1
    return max(tr)


def discrepancy(tr, field, target, s):  # the package's rule: target s sigma, plateau 0.02 s sigma
    for t in range(1, max(tr) + 1):
        if tr[t][field] >= target * s or (t > 1 and tr[t][field] - tr[t - 1][field] < 0.02 * s):
            return t
    return max(tr)


def gcv(x):
    return x['R'] / (1 - x['D']) ** 2


def oracle(tr, d):
    return min(tr, key=lambda t: tr[t]['p'])


rules = [
    ('defaults (the call itself)', None),
    ('discrepancy 0.80, sigma-hat', lambda tr, d: discrepancy(tr, 'm3', 0.80, d['s'])),
    ('discrepancy 0.80, true sigma', lambda tr, d: discrepancy(tr, 'm3', 0.80, 1.0)),
    ('median move 0.674, sigma-hat', lambda tr, d: discrepancy(tr, 'med', 0.674, d['s'])),
    ('GCV, least', lambda tr, d: min(tr, key=lambda t: gcv(tr[t]))),
    ('SURE least, sigma-hat', lambda tr, d: min(tr, key=lambda t: sure(tr[t], d['s']))),
    ('SURE first min, sigma-hat', lambda tr, d: first_min(tr, lambda x: sure(x, d['s']))),
    ('SURE least, true sigma', lambda tr, d: min(tr, key=lambda t: sure(tr[t], 1.0))),
    ('SURE first min, true sigma', lambda tr, d: first_min(tr, lambda x: sure(x, 1.0))),
    ('best count (oracle)', oracle),
]
levels = ['-0.3', '0.01', '0.02', '0.03']
print('| rule | ' + ' | '.join({'-0.3': '0.3|E|'}.get(l, '%d%%' % round(float(l) * 100)) for l in levels) + ' |')
print('|---|' + '---|' * len(levels))
for name, f in rules:
    cells = []
    for l in levels:
        a = o = b = its = n = 0
        worst = (0, '')
        for key, tr in rows.items():
            if key[1] != l or key not in default or key not in best or len(tr) < 2:
                continue
            d = default[key]
            t = d['its'] if f is None else f(tr, d)
            p = d['p'] if f is None else tr[t]['p']
            a += p; o += tr[oracle(tr, d)]['p']; b += best[key]; its += t; n += 1
            if p / best[key] > worst[0]:
                worst = (p / best[key], key[0])
        cells.append('%.3f / %.3f / %.2f %s / %.1f' % (a / o, a / b, worst[0], worst[1], its / n) if n else '-')
    print('| %s | %s |' % (name, ' | '.join(cells)))
print('\nEach cell: mean p2m over the best count\'s / over the tuned rivals\' / the worst shape\'s ratio to its rival / mean count.')
if '--cases' in sys.argv[3:]:
    for key in sorted(rows, key=lambda k: (k[1], k[0])):
        tr, d = rows[key], default.get(key)
        if d:
            print('%-13s %5s sigma-hat/sigma %.2f  ' % (key[0], key[1], d['s'])
                  + ' '.join('%d' % (d['its'] if f is None else f(tr, d)) for _, f in rules))
