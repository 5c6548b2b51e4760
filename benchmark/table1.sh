#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The paper's Table 1 again (Wang et al. 2008, "Parameter setting and the related statistics"):
# its three rows of settings, on stand-ins of its three models at their sizes, with the paper's
# noise protocol (Gaussian, sigma = 0.3|E|, the one it states, for the Buste).
#   bash benchmark/table1.sh [OUT_DIR]      (BUILD=DIR: another build; default build)
# The paper's models are not available; the stand-ins are CGAL data meshes of the same kind:
#   Fig. 4, Face, 34,308 points        -> nefertiti (a face),  NLD 1 iteration, 5x5, k = 15; BIL 1, MST 1
#   Fig. 5, Dragon-head, 100,056 points -> dino (a head),       NLD 3 iterations, 9x9, k = 20; BIL 2, MST 3
#   Fig. 6, Buste, 125,813 points      -> head (a bust),       NLD 3 iterations, 9x9, k = 23; BIL 3, MST 3
# (k: the points in the mean-shift windows, the paper's k; BIL and MST: benchmark/rivals.h, the
# paper's two rivals, with the same k.) Writes OUT_DIR/results.csv (benchmark/accuracy's rows:
# also the package's defaults) and OUT_DIR/table1.md, the paper's figures beside the measured
# ones. Max./Avg. error are, as in the paper, the largest and mean distance between a noisy
# point and its denoised position, x 1e-4, here on the shape scaled into the unit sphere (the
# paper does not give its unit); T_MS the mean-shift seconds, T_D the seconds of one iteration.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-benchmark/results/table1}
bin=${BUILD:-build}
data=${CGAL_DATA:-build/cgal-data}
mkdir -p "$out" "$data/meshes"
for m in nefertiti dino head; do
  [ -f "$data/meshes/$m.off" ] || tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$data" --strip-components=1 "data/meshes/$m.off"
done
csv=$out/results.csv
echo "shape,N,noise_arg,sigma,method,setting,is_default,chamfer_1e4,p2m_1e4,p2m2_1e4,max_disp_1e4,avg_disp_1e4,normal_err_deg,seconds,t_ms,t_d,nonfinite" > "$csv"
while read -r fig mesh n nld_it M k bil_it mst_it; do
  echo "== Fig. $fig: $mesh, $n points" >&2
  ACCURACY_TABLE1="$nld_it $M $k $bil_it $mst_it" "$bin/benchmark/accuracy" "$data/meshes/$mesh.off" "$mesh" "$n" -0.3 1 0 "$csv"
done << 'EOF'
4 nefertiti 34308 1 5 15 1 1
5 dino 100056 3 9 20 2 3
6 head 125813 3 9 23 3 3
EOF
python3 - "$csv" > "$out/table1.md" << 'EOF'
import csv, sys
# Table 1 of the paper: (figure, method) -> iterations, grid, k, max error, avg error, T_MS, T_D
paper = {
    ("4", "BIL"): (1, "-", 15, 89.3, 4.5, "-", 2.77), ("4", "MST"): (1, "-", 15, 51.9, 3.3, 15.1, 3.52),
    ("4", "NLD"): (1, "5x5", 15, 31.3, 2.4, 15.1, 15.31),
    ("5", "BIL"): (2, "-", 20, 78.0, 15.3, "-", 7.56), ("5", "MST"): (3, "-", 20, 75.3, 14.8, 72.4, 13.32),
    ("5", "NLD"): (3, "9x9", 20, 68.9, 14.1, 72.4, 109.92),
    ("6", "BIL"): (3, "-", 23, 131.7, 19.5, "-", 9.03), ("6", "MST"): (3, "-", 23, 96.5, 16.8, 98.7, 14.02),
    ("6", "NLD"): (3, "9x9", 23, 74.2, 13.3, 98.7, 148.58),
}
figure = {"nefertiti": ("4", "Face", 34308), "dino": ("5", "Dragon-head", 100056), "head": ("6", "Buste", 125813)}
short = {"BIL bilateral (Fleishman et al. 2003)": "BIL", "MST mean shift (Hu et al. 2006)": "MST",
         "NLD paper-faithful": "NLD", "NLD (this package, defaults)": "defaults"}
rows = list(csv.DictReader(open(sys.argv[1])))
print("| Fig. | stand-in (points) | method | setting | Max. error (paper) | Avg. error (paper) | T_MS s (paper) | T_D s (paper) | p2m x 1e-4 |")
print("|---|---|---|---|---|---|---|---|---|")
for r in rows:
    if r["method"] == "noisy input":
        print("| %s | %s (%s) | noisy input | sigma = 0.3\\|E\\| | | | | | %.3f |" % (figure[r["shape"]][0], r["shape"], r["N"], float(r["p2m_1e4"])))
        continue
    m = short[r["method"]]
    fig = figure[r["shape"]][0]
    p = paper.get((fig, m))
    def both(value, ref):
        return value + (" (" + str(ref) + ")" if p else "")
    tms = "%.2f" % float(r["t_ms"]) if m in ("NLD", "defaults") else "-"
    td = "%.2f" % float(r["t_d"]) if m in ("NLD", "defaults") else "%.2f (all)" % float(r["seconds"])
    cells = [fig, "%s (%s)" % (r["shape"], r["N"]), m, r["setting"],
             both("%.1f" % float(r["max_disp_1e4"]), p[3] if p else ""),
             both("%.1f" % float(r["avg_disp_1e4"]), p[4] if p else ""),
             both(tms, p[5] if p else ""), both(td, p[6] if p else ""), "%.3f" % float(r["p2m_1e4"])]
    print("| " + " | ".join(cells) + " |")
EOF
echo "table1.sh: $out/table1.md" >&2
