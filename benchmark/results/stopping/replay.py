#!/usr/bin/env python3
"""Replays stopping rules of the discrepancy principle on clouds with neighbor groups.

traces.csv: one accuracy-benchmark row (no header) per shape and noise level, 50K points, 2% and
3%, seed 1, made by a temporary build of f1b5d3a plus experiment.patch (NLD_CONFIGS key cap=-20:
the package's defaults, 20 iterations whatever the rule says; the setting column then lists
rho after each iteration, "p2m" the mean squared distance to the mesh x 1e-4 of the points after
each iteration, "moved" the mean distance of the ~4096 watched points to their input positions
after each iteration (Report::mean_displacement), sigma the package's sigma-hat, groups its
neighbor groups). The rule: stop after iteration t when moved >= tau sigma, or when t > 1 and the
iteration added less than plateau sigma to moved, or at the cap. Cases without groups keep the
rule of the clouds without groups (0.75, 0.02, 10) in every line. Prints, per set of shapes
and noise level, the mean p2m x 1e-4 of the best count per case (<= 20), of the rule of
f1b5d3a for all clouds, and of grouped settings; then the same with the true sigma (the
"sigma given" rows).

    python3 benchmark/results/stopping/replay.py
"""
import csv, os, re, statistics

here = os.path.dirname(os.path.abspath(__file__))
EIGHT = {'casting', 'chair', 'camel', 'cow', 'duck', 'eight', 'elephant', 'coverrear_Lp'}
cases = {}
for r in csv.reader(open(os.path.join(here, 'traces.csv'))):
    s = r[5]
    p2m = [float(x) for x in s.split(' p2m ')[1].split(' moved')[0].split()]
    moved = [float(x) for x in s.split(' moved ')[1].split(',')[0].split()]
    g = re.search(r'groups=(\d+)', s)
    cases[(r[0], r[2])] = dict(p2m=p2m, moved=moved, sigma_hat=float(re.search(r'sigma=([\d.e-]+)', s).group(1)),
                               sigma=float(r[3]), groups=int(g.group(1)) if g else 1)


def stop(c, tau, plateau, cap, true_sigma=False):
    d = cases[c]
    sigma = d['sigma'] if true_sigma else d['sigma_hat']
    if d['groups'] == 1:
        tau, plateau, cap = 0.75, 0.02, 10
    before = 0.
    for t in range(1, cap + 1):
        m = d['moved'][t - 1]
        if m >= tau * sigma or (t > 1 and m - before < plateau * sigma):
            return t
        before = m
    return cap


RULES = [('rule of f1b5d3a (0.75, 0.02, 10)', 0.75, 0.02, 10)] + [
    ('tau %.2f, plateau %.3f, cap 20' % (a, b), a, b, 20) for a in (0.75, 0.8, 0.85, 0.9) for b in (0.02, 0.015, 0.01)]
for true_sigma in (False, True):
    print('\n== sigma: %s' % ('the true one (sigma given)' if true_sigma else "the package's sigma-hat (defaults)"))
    for level in ('0.02', '0.03'):
        for name, keep in (('8 shapes', lambda s: s in EIGHT), ('10 others', lambda s: s not in EIGHT)):
            sel = sorted(c for c in cases if c[1] == level and keep(c[0]))
            best = [min(range(20), key=lambda t: cases[c]['p2m'][t]) + 1 for c in sel]
            print('%s%%, %s: %s' % (level[-1], name, ' '.join('%s(G=%d)' % (c[0], cases[c]['groups']) for c in sel)))
            print('  %-34s %.3f  counts %s' % ('best count per case (<= 20)',
                  statistics.mean(cases[c]['p2m'][t - 1] for c, t in zip(sel, best)), best))
            for rule, tau, plateau, cap in RULES:
                ts = [stop(c, tau, plateau, cap, true_sigma) for c in sel]
                print('  %-34s %.3f  counts %s' % (rule, statistics.mean(cases[c]['p2m'][t - 1] for c, t in zip(sel, ts)), ts))
