#!/usr/bin/env python3
"""The spread across chair's seat of the points of a dumped accuracy run (README, "When to stop
with groups"). Dump first (every run of the full sweep, about 3 minutes, 400 MB of .vtk):

    mkdir -p DIR && ACCURACY_DUMP_DIR=DIR build/benchmark/accuracy ../shared/data/punet15/chair.off \
        chair 50000 0.03 1 0 DIR/results.csv
    python3 benchmark/results/stopping/seat_spread.py DIR 0 1 2 32

Arguments after DIR: run numbers (DIR/runs.csv lists them: 0 the clean sample, 1 the noisy
input, 2 the package's defaults, 32 CGAL jet smoothing with k = 192). The seat is a plate
about 0.02 thick whose plane is y + 0.35 z = 0.123 (the clean points lie at 0.113 and 0.133);
for the points whose clean position is on it (0 < x < 0.25, 0.05 < z < 0.2), prints the mean
and standard deviation of y + 0.35 z and five quantiles. Measured at commit f1b5d3a: clean
sd 0.0101, noisy 0.0331, the package 0.0220 (10 iterations, the cap), jet k = 192 0.0112.
"""
import sys


def load(path):
    lines = open(path).read().split('\n')
    n = int(lines[4].split()[1])
    return [tuple(map(float, l.split())) for l in lines[5:5 + n]]


d = sys.argv[1]
clean = load('%s/run0.vtk' % d)
for run in sys.argv[2:]:
    pts = load('%s/run%s.vtk' % (d, run))
    v = sorted(p[1] + 0.35 * p[2] for p, c in zip(pts, clean)
               if 0 < c[0] < 0.25 and 0.05 < c[2] < 0.2 and 0.1 < c[1] + 0.35 * c[2] < 0.145)
    n = len(v)
    m = sum(v) / n
    sd = (sum((x - m) ** 2 for x in v) / n) ** .5
    print('run %s: %d points, mean %.4f, sd %.4f, quantiles 5/25/50/75/95%%: %s' % (
        run, n, m, sd, ' '.join('%.3f' % v[int(q * n)] for q in (0.05, 0.25, 0.5, 0.75, 0.95))))
