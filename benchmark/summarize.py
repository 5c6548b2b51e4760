#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables and plot from benchmark/run_accuracy.sh's CSV (standard library only; the plot
needs gnuplot). Usage: summarize.py results.csv [more.csv ...] out-dir
(several CSVs: the parts of one split run, e.g. SIZES= / SHAPES= of run_accuracy.sh; a later
CSV's rows replace an earlier one's for the same size, shape, noise and method, so that a
PACKAGE_ONLY=1 run after a change to the package is summarized with the rivals of an older run).
--tuned (the dev and test presets of run_accuracy.sh; anywhere on the command line): adds the
tuned-target tables, the defaults against the best run per shape of the tuned rivals (CGAL jet,
CGAL bilateral and PCL MovingLeastSquares, whichever of them the CSVs hold)."""
import csv, math, os, subprocess, sys
from collections import defaultdict

tuned = "--tuned" in sys.argv
args = [a for a in sys.argv[1:] if a != "--tuned"]
if len(args) < 2: sys.exit(__doc__)
rows = []
for f in args[:-1]:
    new = list(csv.DictReader(open(f)))
    replaced = {(r["N"], r["shape"], r["noise_arg"], r["method"]) for r in new}
    rows = [r for r in rows if (r["N"], r["shape"], r["noise_arg"], r["method"]) not in replaced] + new
out = args[-1]
def noise_label(a):
    a = float(a)
    return "%g|E|" % -a if a < 0 else "%g%%" % (a * 100)
metrics = ["p2m_1e4", "p2m2_1e4", "chamfer_1e4", "normal_err_deg", "max_disp_1e4", "avg_disp_1e4", "seconds"]
methods = []
for r in rows:
    if r["method"] not in methods: methods.append(r["method"])
# per (N, shape, noise, method): the default run and the best run (least p2m)
groups = defaultdict(list)
for r in rows:
    groups[(r["N"], r["shape"], r["noise_arg"], r["method"])].append(r)
def pick(runs, best):
    if best: return min(runs, key=lambda r: float(r["p2m_1e4"]))
    d = [r for r in runs if r["is_default"] == "1"]
    return d[0] if d else runs[0]
lines = []
sizes = sorted({r["N"] for r in rows}, key=int)
# noise levels in increasing order of their standard deviation (0.3|E| is the lightest)
sig = defaultdict(list)
for r in rows: sig[r["noise_arg"]].append(float(r["sigma"]))
noises = sorted(sig, key=lambda a: sum(sig[a]) / len(sig[a]))
variants = []
# rows of one run per case: no sweep, no "best per shape"
SINGLE = ("noisy input", "NLD (this package, defaults)", "NLD (this package, sigma given)")
for m in methods:
    variants.append((m, False))
    if m not in SINGLE: variants.append((m, True))
def vname(v): return v[0] + (" (best per shape)" if v[1] else (" (defaults)" if v[0] not in SINGLE else ""))
plot = defaultdict(dict)
for n in sizes:
    lines.append("## Averaged over shapes, N = %s\n" % n)
    lines.append("Mean over the shapes of each metric; point-to-mesh (p2m), two-way p2m and Chamfer are mean squared distances x 1e-4 on the unit-radius shape; normal error in degrees; displacement from the noisy input x 1e-4 (the paper's Table 1 metric).\n")
    for noise in noises:
        shapes = sorted({r["shape"] for r in rows if r["N"] == n and r["noise_arg"] == noise})
        lines.append("### noise %s (%d shapes)\n" % (noise_label(noise), len(shapes)))
        lines.append("| method | p2m | two-way p2m | Chamfer | normal err. | max disp. | avg disp. | seconds |")
        lines.append("|---|---|---|---|---|---|---|---|")
        for v in variants:
            vals = defaultdict(float); cnt = 0
            for s in shapes:
                runs = groups.get((n, s, noise, v[0]))
                if not runs: continue
                r = pick(runs, v[1]); cnt += 1
                for k in metrics: vals[k] += float(r[k])
            if cnt == 0: continue
            lines.append("| %s | %s |" % (vname(v), " | ".join("%.3f" % (vals[k] / cnt) for k in metrics)))
            plot[(n, vname(v))][noise] = vals["p2m_1e4"] / cnt
        lines.append("")
    lines.append("## Per shape, N = %s (p2m x 1e-4; best setting in brackets)\n" % n)
    for noise in noises:
        shapes = sorted({r["shape"] for r in rows if r["N"] == n and r["noise_arg"] == noise})
        lines.append("### noise %s\n" % noise_label(noise))
        lines.append("| shape | " + " | ".join(vname(v) for v in variants) + " |")
        lines.append("|---" * (len(variants) + 1) + "|")
        for s in shapes:
            cells = []
            for v in variants:
                runs = groups.get((n, s, noise, v[0]))
                if not runs: cells.append("-"); continue
                r = pick(runs, v[1])
                cells.append("%.3f" % float(r["p2m_1e4"]) + (" [%s]" % r["setting"] if v[1] else ""))
            lines.append("| %s | %s |" % (s, " | ".join(cells)))
        lines.append("")
# The issue's target: the defaults' mean p2m against each rival's best per shape, and how
# many shapes the defaults win against every run of every rival (a per-shape oracle). The
# package's other rows (sigma given, NLD_CONFIGS) are not rivals.
DEFAULT = "NLD (this package, defaults)"
rivals = [m for m in methods if m not in SINGLE and not (m.startswith("NLD ") and m != "NLD paper-faithful")]
target = ["## The target: defaults against every rival's best per shape\n",
          "Mean p2m x 1e-4 of the defaults; the lowest mean over the rivals of their best setting per shape; the shapes where the defaults beat every run of every rival.\n",
          "| N | noise | shapes | defaults | best rival (best per shape) | lowest? | best of CGAL's smoothers | defaults first on |", "|---|---|---|---|---|---|---|---|"]
for n in sizes:
    for noise in noises:
        shapes = [s for s in sorted({r["shape"] for r in rows if r["N"] == n and r["noise_arg"] == noise})
                  if (n, s, noise, DEFAULT) in groups]
        if not shapes: continue
        d = {s: float(pick(groups[(n, s, noise, DEFAULT)], False)["p2m_1e4"]) for s in shapes}
        best = {}
        for m in rivals:
            if all((n, s, noise, m) in groups for s in shapes):
                best[m] = sum(float(pick(groups[(n, s, noise, m)], True)["p2m_1e4"]) for s in shapes) / len(shapes)
        if not best: continue
        top = min(best, key=best.get)
        mean = sum(d.values()) / len(shapes)
        first = [s for s in shapes if all(d[s] < float(pick(groups[(n, s, noise, m)], True)["p2m_1e4"])
                                          for m in rivals if (n, s, noise, m) in groups)]
        cgal = [m for m in best if m.startswith("CGAL ")]
        top_cgal = "%.3f (%s)" % (best[min(cgal, key=best.get)], min(cgal, key=best.get)) if cgal else "-"
        target.append("| %s | %s | %d | %.3f | %.3f (%s) | %s | %s | %d of %d |" % (
            n, noise_label(noise).replace("|", "\\|"), len(shapes), mean, best[top], top, "yes" if mean < best[top] else "**no**",
            top_cgal, len(first), len(shapes)))
# The tuned target (dev and test presets): per shape, the defaults against the best run of any
# tuned rival (the least p2m, or the least Chamfer, over every setting of all of them), then
# over the shapes: the two means and their ratio, the geometric mean of the per-shape ratios,
# the worst shape, and the shapes where the defaults are at or below the best rival.
TUNED = ("CGAL jet_smooth_point_set", "CGAL bilateral_smooth_point_set", "PCL MovingLeastSquares")
SHORT = {"CGAL jet_smooth_point_set": "jet", "CGAL bilateral_smooth_point_set": "bilateral", "PCL MovingLeastSquares": "MLS"}
def tuned_table(metric, label):
    t = ["## Tuned target (%s): the defaults against the best tuned rival per shape\n" % label,
         "Per shape, the best rival is the least %s over every run of %s on that shape and noise (a per-shape oracle); "
         "the means are over the shapes (x 1e-4); ratio = defaults / best rival; at or below: the shapes where the defaults' %s "
         "is at most the best rival's; best rival: how often each rival gives it.\n" % (label, ", ".join(m for m in TUNED), label),
         "| N | noise | shapes | defaults | best rival | ratio of means | geometric mean of ratios | worst shape (ratio) | at or below | best rival |",
         "|---|---|---|---|---|---|---|---|---|---|"]
    for n in sizes:
        for noise in noises:
            shapes = sorted({r["shape"] for r in rows if r["N"] == n and r["noise_arg"] == noise})
            d, b, who = {}, {}, defaultdict(int)
            for s in shapes:
                runs = [(r, m) for m in TUNED for r in groups.get((n, s, noise, m), [])]
                if (n, s, noise, DEFAULT) not in groups or not runs: continue
                d[s] = float(pick(groups[(n, s, noise, DEFAULT)], False)[metric])
                r, m = min(runs, key=lambda x: float(x[0][metric]))
                b[s] = float(r[metric])
                who[SHORT[m]] += 1
            if not d: continue
            ratio = {s: d[s] / b[s] if b[s] > 0 else float("inf") for s in d}
            worst = max(ratio, key=ratio.get)
            gm = math.exp(sum(math.log(x) for x in ratio.values()) / len(ratio)) if all(0 < x < float("inf") for x in ratio.values()) else float("nan")
            md, mb = sum(d.values()) / len(d), sum(b.values()) / len(b)
            t.append("| %s | %s | %d | %.4f | %.4f | %.3f | %.3f | %s (%.2f) | %d of %d | %s |" % (
                n, noise_label(noise).replace("|", "\\|"), len(d), md, mb, md / mb, gm, worst, ratio[worst],
                sum(1 for x in ratio.values() if x <= 1), len(d), " ".join("%s %d" % (k, who[k]) for k in ("jet", "bilateral", "MLS") if who[k])))
    return t + [""]
if tuned:
    target += [""] + tuned_table("p2m_1e4", "p2m") + tuned_table("chamfer_1e4", "Chamfer")
lines = target + [""] + lines
open(os.path.join(out, "tables.md"), "w").write("\n".join(lines) + "\n")
# error against noise level, per method: noise.png for the first size, noise_N.png for the others
for n in sizes:
    stem = "noise" if n == sizes[0] else "noise_" + n
    dat = os.path.join(out, stem + ".dat")
    with open(dat, "w") as f:
        names = [vname(v) for v in variants if (n, vname(v)) in plot]
        f.write("# noise " + " | ".join(names) + "\n")
        for i, noise in enumerate(noises):
            f.write('%d "%s" ' % (i, noise_label(noise)) + " ".join("%.5f" % plot[(n, nm)].get(noise, float("nan")) for nm in names) + "\n")
    if len(noises) < 2: continue # a single noise level: no curve to plot
    try:
        script = 'set terminal pngcairo size 1000,800 noenhanced; set output "%s"; set logscale y; set key below; set ylabel "point-to-mesh mean squared distance x 1e-4"; set xlabel "noise"; set title "Error against noise level, N = %s (mean over shapes)";' % (os.path.join(out, stem + ".png"), n)
        script += "plot " + ", ".join('"%s" using 1:%d:xtic(2) with linespoints title "%s"' % (dat, i + 3, nm.replace('"', "")) for i, nm in enumerate(names))
        subprocess.run(["gnuplot", "-e", script], check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        print("summarize.py: no plot (%s); install gnuplot" % e, file=sys.stderr)
print(open(os.path.join(out, "tables.md")).read().split("## Per shape")[0])
