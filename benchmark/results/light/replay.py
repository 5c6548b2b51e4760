"""Replays iteration rules under light noise on the runs of this directory.

    python3 benchmark/results/light/replay.py [BENT FLAT MOST]   (default 0.24 0.19 3)

For each CSV (l10: 18 shapes at 10K points, l50: 8 shapes at 50K, v50: 10 more shapes at 50K,
all at the paper's 0.3|E| noise), the matching .bending.txt holds one line per NLD run,
"KR median p75 p90 rho RHO sigma SIGMA-HAT": the median (75th, 90th percentile) of |H| r after
the first jets (Report::bending is the median). The rule: 1 iteration if the median > BENT,
2 if > FLAT, else MOST; replayed from the fixed-count rows "NLD it=N". Printed: the mean p2m
(x 1e-4) of the rule, of one iteration (the previous default), of the discrepancy rule with
the true sigma ("sigma given"), with sigma-hat ("defaults" in these files: they come from a
build that switched the one-iteration rule off), of the best count per shape, and of 3.
"""
import csv
import os
import sys

bent, flat, most = (float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])) if len(sys.argv) > 3 else (0.24, 0.19, 3)
here = os.path.dirname(os.path.abspath(__file__))
for name in ("l10", "l50", "v50"):
    rows = [r for r in csv.reader(open(os.path.join(here, name + ".csv"))) if r[0] != "shape"]
    bending = [l.split() for l in open(os.path.join(here, name + ".bending.txt"))][::7]  # 7 NLD runs per shape
    shapes = [r[0] for r in rows if r[4] == "noisy input"]
    total = {"rule": 0.0, "one": 0.0, "sigma": 0.0, "sigma-hat": 0.0, "best": 0.0, "three": 0.0}
    for shape, b in zip(shapes, bending):
        get = lambda m: [float(r[8]) for r in rows if r[0] == shape and r[4] == m][0]
        its = {i: get("NLD it=%d" % i) for i in (1, 2, 3, 4, 6)}
        med = float(b[1])
        n = 1 if med > bent else 2 if med > flat else most
        total["rule"] += its[n]
        total["one"] += its[1]
        total["three"] += its[3]
        total["sigma"] += get("NLD (this package, sigma given)")
        total["sigma-hat"] += get("NLD (this package, defaults)")
        total["best"] += min(its.values())
    print(name, len(shapes), "shapes:", " ".join("%s %.5f" % (k, v / len(shapes)) for k, v in total.items()))
