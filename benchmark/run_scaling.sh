#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Time and peak memory against the number of points, this package against CGAL's smoothers.
#   bash benchmark/run_scaling.sh [sizes] [output-dir]      (default sizes: "10000 100000 1000000")
# Each (N, method) runs in its own process (benchmark/scaling.cpp), so that the peak resident
# memory is the method's own: N points sampled from fandisk (benchmark/sampling.h, seed 1) with
# Gaussian noise of 1% of the radius, in the sampler's (random) order. Methods: this package with
# Parallel_if_available_tag and with Sequential_tag (defaults but 3 iterations, the target of
# the speed issue; 9 x 9 grids), and with its defaults (nld-auto: the iterations by the rule);
# CGAL::jet_estimate_normals (k = 48) + 3 x CGAL::bilateral_smooth_point_set (k = 48);
# CGAL::jet_smooth_point_set (k = 24); CGAL's functions with Parallel_if_available_tag.
# Each row also gives the output's mean squared distance to the mesh (p2m, x 1e-4), so that
# the times compare methods at their accuracy.
# Writes scaling.csv, table.md and run.txt (command, commit, machine).
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=${1:-"10000 100000 1000000"}
out=${2:-benchmark/results/scaling}
mkdir -p "$out"
[ -x build/benchmark/scaling ] || bash scripts/setup.sh build
mesh=../shared/data/punet15/fandisk.off
csv="$out/scaling.csv"
echo "method,N,seconds,peak_rss_MiB,baseline_rss_MiB,t_neighbors,t_normals,t_mean_shift,t_iterations,t_final,k,hwm_neighbors,hwm_normals,hwm_mean_shift,hwm_iterations,hwm_end,iterations,groups,p2m_1e4" > "$csv"
{
  echo "command: bash benchmark/run_scaling.sh \"$sizes\" $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- . ':!benchmark/results' ':!doc' ':!README.md' 2>/dev/null || echo ' (with uncommitted changes to the code)')"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/run.txt"
for n in $sizes; do
  for m in none nld-par nld-seq nld-auto bilateral jet; do
    echo "== N=$n $m" >&2
    ./build/benchmark/scaling "$mesh" "$n" "$m" >> "$csv"
  done
done
python3 - "$csv" "$out/table.md" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {(r["method"], int(r["N"])): r for r in rows}
sizes = sorted({int(r["N"]) for r in rows})
f = open(sys.argv[2], "w")
f.write("| N | method | seconds | points/s | ratio to CGAL bilateral | peak MiB | bytes/point over baseline | p2m x 1e-4 |\n")
f.write("|---|---|---|---|---|---|---|---|\n")
for n in sizes:
    bil = float(by[("bilateral", n)]["seconds"]) if ("bilateral", n) in by else None
    base = float(by[("none", n)]["peak_rss_MiB"]) if ("none", n) in by else 0.0
    for m in ["nld-par", "nld-seq", "nld-auto", "bilateral", "jet"]:
        r = by.get((m, n))
        if not r:
            continue
        t = float(r["seconds"]); peak = float(r["peak_rss_MiB"])
        ratio = "%.2f" % (t / bil) if bil else "-"
        name = "nld-auto (%s iterations)" % r["iterations"] if m == "nld-auto" else m
        if m.startswith("nld") and r.get("groups") and int(r["groups"]) > 1:
            name += ", %s groups" % r["groups"]
        p2m = "%.4f" % float(r["p2m_1e4"]) if r.get("p2m_1e4") else "-"
        f.write("| %d | %s | %.2f | %.0f | %s | %.0f | %.0f | %s |\n" % (n, name, t, n / t, ratio, peak, (peak - base) * 1048576 / n, p2m))
f.write("\nStages of this package (seconds; peak MiB at the end of the stage):\n\n")
f.write("| N | tag | neighbors | CGAL normals (jet + MST) | mean shift | 3 iterations | final normals | k | peak after neighbors / normals / mean shift / iterations |\n")
f.write("|---|---|---|---|---|---|---|---|---|\n")
for n in sizes:
    for m in ["nld-par", "nld-seq"]:
        r = by.get((m, n))
        if not r:
            continue
        f.write("| %d | %s | %.2f | %.2f | %.2f | %.2f | %.2f | %s | %.0f / %.0f / %.0f / %.0f |\n" % (
            n, "Parallel" if m == "nld-par" else "Sequential", float(r["t_neighbors"]), float(r["t_normals"]),
            float(r["t_mean_shift"]), float(r["t_iterations"]), float(r["t_final"]), r["k"],
            float(r["hwm_neighbors"]), float(r["hwm_normals"]), float(r["hwm_mean_shift"]), float(r["hwm_iterations"])))
f.write("\n")
for n in sizes:
    if ("nld-par", n) in by and ("nld-seq", n) in by:
        f.write("- N = %d: Sequential / Parallel = %.2f\n" % (n, float(by[("nld-seq", n)]["seconds"]) / float(by[("nld-par", n)]["seconds"])))
if len(sizes) > 1 and all(("nld-par", n) in by for n in sizes):
    a, b = sizes[-2], sizes[-1]
    pa = float(by[("nld-par", a)]["seconds"]) / a
    pb = float(by[("nld-par", b)]["seconds"]) / b
    f.write("- time per point at N = %d over N = %d (Parallel): %.2f\n" % (b, a, pb / pa))
EOF
cat "$out/table.md"
