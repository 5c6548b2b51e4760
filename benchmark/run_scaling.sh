#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Time and peak memory against the number of points, this package against CGAL's smoothers.
#   bash benchmark/run_scaling.sh [sizes] [output-dir]      (default sizes: "10000 100000 1000000")
# Environment: MESHES (default: fandisk), NOISES (default: 0.01), METHODS (default:
# "none nld-auto nld-par nld-seq bilateral jet").
# Each (mesh, noise, N, method) runs in its own process (benchmark/scaling.cpp), so that the
# peak resident memory is the method's own: N points sampled from the mesh (benchmark/sampling.h,
# seed 1) with Gaussian noise of NOISE times the radius, in the sampler's (random) order.
# Methods: this package with its defaults (nld-auto, the headline: what a user gets, its own
# choice of neighbors and iterations; nld-auto-seq: the same with Sequential_tag), and with 3
# iterations given (nld-par, nld-seq: Parallel_if_available_tag, Sequential_tag);
# CGAL::jet_estimate_normals (k = 48) + 3 x CGAL::bilateral_smooth_point_set (k = 48);
# CGAL::jet_smooth_point_set (k = 24); CGAL's functions with Parallel_if_available_tag.
# Each row also gives the output's mean squared distance to the mesh (p2m, x 1e-4), so that
# the times compare methods at their accuracy; the ratios are to CGAL bilateral and CGAL jet of
# the same mesh, noise and N, in the same run.
# table.md ends with the roofline of the default call's rows (benchmark/roofline.py): each stage's
# estimated operations and memory traffic against the machine's peak and bandwidth, measured first
# by benchmark/machine_peak.
# Writes scaling.csv, machine.csv, table.md and run.txt (command, commit, machine).
set -euo pipefail
cd "$(dirname "$0")/.."
sizes=${1:-"10000 100000 1000000"}
out=${2:-benchmark/results/scaling}
meshes=${MESHES:-../shared/data/punet15/fandisk.off}
noises=${NOISES:-0.01}
methods=${METHODS:-"none nld-auto nld-par nld-seq bilateral jet"}
build=${BUILD:-build}
mkdir -p "$out"
[ -x "$build/benchmark/scaling" ] && [ -x "$build/benchmark/machine_peak" ] || bash scripts/setup.sh --all "$build"
# The machine's limits for the roofline (benchmark/roofline.py): peak flops and memory bandwidth.
"$build/benchmark/machine_peak" > "$out/machine.csv"
csv="$out/scaling.csv"
echo "mesh,noise,method,N,seconds,peak_rss_MiB,baseline_rss_MiB,t_neighbors,t_normals,t_mean_shift,t_iterations,t_final,k,hwm_neighbors,hwm_normals,hwm_mean_shift,hwm_iterations,hwm_end,iterations,groups,t_jets,t_sheets,t_intensities,t_grids,t_update,p2m_1e4" > "$csv"
{
  echo "command: MESHES=\"$meshes\" NOISES=\"$noises\" METHODS=\"$methods\" bash benchmark/run_scaling.sh \"$sizes\" $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- . ':!benchmark/results' ':!doc' ':!README.md' 2>/dev/null || echo ' (with uncommitted changes to the code)')"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
  echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out/run.txt"
for mesh in $meshes; do
  name=$(basename "$mesh" .off)
  for noise in $noises; do
    for n in $sizes; do
      for m in $methods; do
        echo "== $name noise=$noise N=$n $m" >&2
        "$build/benchmark/scaling" "$mesh" "$n" "$m" "$noise" 2>/dev/null | sed "s/^/$name,$noise,/" >> "$csv"
      done
    done
  done
done
python3 - "$csv" "$out/table.md" <<'EOF'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
by = {(r["mesh"], r["noise"], r["method"], int(r["N"])): r for r in rows}
cases = []
for r in rows:
    c = (r["mesh"], r["noise"])
    if c not in cases:
        cases.append(c)
sizes = sorted({int(r["N"]) for r in rows})
f = open(sys.argv[2], "w")
f.write("| mesh | noise | N | method | seconds | points/s | ratio to CGAL bilateral | ratio to CGAL jet | peak MiB | bytes/point over baseline | p2m x 1e-4 |\n")
f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
for mesh, noise in cases:
    for n in sizes:
        get = lambda m: by.get((mesh, noise, m, n))
        bil = float(get("bilateral")["seconds"]) if get("bilateral") else None
        jet = float(get("jet")["seconds"]) if get("jet") else None
        base = float(get("none")["peak_rss_MiB"]) if get("none") else 0.0
        for m in ["nld-auto", "nld-auto-seq", "nld-par", "nld-seq", "bilateral", "jet"]:
            r = get(m)
            if not r:
                continue
            t = float(r["seconds"]); peak = float(r["peak_rss_MiB"])
            name = {"nld-auto": "**NLD defaults** (%s iterations, k = %s)" % (r["iterations"], r["k"]),
                    "nld-auto-seq": "NLD defaults, Sequential_tag",
                    "nld-par": "NLD, 3 iterations given", "nld-seq": "NLD, 3 iterations, Sequential_tag"}.get(m, "CGAL " + m)
            if m.startswith("nld") and r.get("groups") and int(r["groups"]) > 1:
                name += ", %s groups" % r["groups"]
            ratio = lambda ref: "%.2f" % (t / ref) if ref else "-"
            p2m = "%.4f" % float(r["p2m_1e4"]) if r.get("p2m_1e4") else "-"
            f.write("| %s | %s | %d | %s | %.2f | %.0f | %s | %s | %.0f | %.0f | %s |\n" % (
                mesh, noise, n, name, t, n / t, ratio(bil), ratio(jet), peak, (peak - base) * 1048576 / n, p2m))
f.write("\nStages of this package (seconds; peak MiB at the end of the stage):\n\n")
f.write("| mesh | noise | N | run | neighbors | CGAL normals (jet + MST) and thin-part test | mean shift | iterations | final normals | k | peak after neighbors / normals / mean shift / iterations |\n")
f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
for mesh, noise in cases:
    for n in sizes:
        for m in ["nld-auto", "nld-auto-seq", "nld-par", "nld-seq"]:
            r = by.get((mesh, noise, m, n))
            if not r:
                continue
            f.write("| %s | %s | %d | %s | %.2f | %.2f | %.2f | %.2f (%s) | %.2f | %s | %.0f / %.0f / %.0f / %.0f |\n" % (
                mesh, noise, n, m, float(r["t_neighbors"]), float(r["t_normals"]), float(r["t_mean_shift"]),
                float(r["t_iterations"]), r["iterations"], float(r["t_final"]), r["k"],
                float(r["hwm_neighbors"]), float(r["hwm_normals"]), float(r["hwm_mean_shift"]), float(r["hwm_iterations"])))
f.write("\n")
for mesh, noise in cases:
    for n in sizes:
        for par, seq in [("nld-auto", "nld-auto-seq"), ("nld-par", "nld-seq")]:
            a, b = by.get((mesh, noise, par, n)), by.get((mesh, noise, seq, n))
            if a and b:
                f.write("- %s, noise %s, N = %d: Sequential / Parallel (%s) = %.2f\n" % (
                    mesh, noise, n, par, float(b["seconds"]) / float(a["seconds"])))
    for m in ["nld-auto", "nld-par"]:
        if len(sizes) > 1 and all((mesh, noise, m, n) in by for n in sizes):
            a, b = sizes[-2], sizes[-1]
            pa = float(by[(mesh, noise, m, a)]["seconds"]) / a
            pb = float(by[(mesh, noise, m, b)]["seconds"]) / b
            f.write("- %s, noise %s (%s): time per point at N = %d over N = %d: %.2f\n" % (mesh, noise, m, b, a, pb / pa))
EOF
python3 benchmark/roofline.py "$csv" "$out/machine.csv" >> "$out/table.md"
cat "$out/table.md"
