#!/usr/bin/env python3
"""Replays group-count rules on the fixed-count sweeps of this directory.

sweep.csv: the accuracy benchmark's rows (no header) of runs with the group count forced to
G = 2, 3, 4, 6 ("NLD k=0 it=0 g=G", experiment.patch), the defaults of the rule before
(dense_rho 0.45, no cap), and one "NLD k=24 it=1 est=1" row per case whose setting gives the
noise estimates (s24 sigma-hat on 24 neighbors, r24 / r48 rho, c64 the coarse sigma-hat) and
the median |H| r of jets on 96 to 768 neighbors (b96 ... b768; r384 the rho on 384). Prints per
case the count of the rule before, of this rule (neighbor_groups(): dense_rho 0.35,
saturated_growth 1.07, at most 2 groups where b384 > thin_bending 1.67 x r384, 384 = 4 K), the
best count, and the means per set and noise level. G = 5 is not swept: its error is taken as
the mean of G = 4 and G = 6, and G > 6 as G = 6. The est row prints its estimates to 3 digits
(the benchmark's setprecision(3)), so near a threshold the pipeline can decide otherwise (eight
at 2%: growth 1.069 here, groups in the pipeline; genus3, fandisk, kitten, cross at 2% as close;
armadillo's rho* at the G = 2 / 3 boundary). Python's round() rounds halves to even, std::round
away from zero (no case here is at a half).
"""
import collections, csv, os, re

here = os.path.dirname(os.path.abspath(__file__))
EIGHT = {'casting', 'chair', 'camel', 'cow', 'duck', 'eight', 'elephant', 'coverrear_Lp'}
err = collections.defaultdict(dict)   # (noise, shape) -> {G: p2m}
before = {}                           # (noise, shape) -> (G, p2m) of the rule before
feat = {}
for r in csv.reader(open(os.path.join(here, 'sweep.csv'))):
    key = (r[2], r[0])
    m = re.search(r'NLD k=0 it=0 g=(\d)$', r[4])
    if m:
        err[key][int(m.group(1))] = float(r[8])
    elif r[4].startswith('NLD (this package, defaults'):
        g = re.search(r'groups=(\d+)', r[5])
        before[key] = (int(g.group(1)) if g else 1, float(r[8]))
    elif 'est=1' in r[4]:
        st = r[5]
        v = {k: float(x) for k, x in re.findall(r'\b([a-z]+\d+)=([0-9.e-]+)', st)}
        if 'b384' not in v:
            continue  # est rows of a build before the bending columns
        feat[key] = dict(rho_star=v['r24'] * v['c64'] / v['s24'], growth=v['r48'] / v['r24'], b384=v['b384'], r384=v['r384'])
for key, (g, p) in before.items():
    err[key].setdefault(g, p)  # the rule before ran with no groups (G = 1) or one of the swept counts

def p2m(key, g):
    e = err[key]
    g = min(g, 6)
    if g in e:
        return e[g]
    if g == 5 and 4 in e and 6 in e:
        return (e[4] + e[6]) / 2
    return float('nan')

def rule(f, dense_rho=0.35, thin_bending=1.67):
    g = round((f['rho_star'] / dense_rho) ** 2)
    if g < 2 or f['growth'] < 1.07:
        return 1
    if g > 2 and not f['b384'] <= thin_bending * f['r384']:
        return 2
    return g

means = collections.defaultdict(lambda: [0, 0., 0., 0.])
print('%-5s %-13s %7s %7s %6s   %-13s %-13s %-13s' % ('noise', 'shape', 'rho*', 'growth', 'b/r384', 'before', 'this rule', 'best count'))
for key in sorted(feat):
    if key not in before:
        continue
    f = feat[key]
    g = rule(f)
    best = min(err[key], key=err[key].get)
    print('%-5s %-13s %7.3f %7.3f %6.2f   G=%d %8.3f   G=%d %8.3f   G=%d %8.3f' % (
        key[0], key[1], f['rho_star'], f['growth'], f['b384'] / f['r384'], before[key][0], before[key][1], g, p2m(key, g), best, err[key][best]))
    m = means[('8 shapes' if key[1] in EIGHT else '10 other shapes', key[0])]
    m[0] += 1; m[1] += before[key][1]; m[2] += p2m(key, g); m[3] += err[key][best]
print()
for (group, noise), m in sorted(means.items()):
    print('%-16s noise %s (%d shapes): rule before %.3f, this rule %.3f, best count per shape %.3f' % (
        group, noise, m[0], m[1] / m[0], m[2] / m[0], m[3] / m[0]))
