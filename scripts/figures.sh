#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders the figures of doc/ and the README from the benchmarks' outputs (never by hand).
#   bash scripts/figures.sh [noise]      (noise: a fraction of the radius, default 0.02)
#   bash scripts/figures.sh --plots      (only steps 3 and 4, from the committed results)
# 1. runs benchmark/accuracy with ACCURACY_DUMP_DIR on a shape with sharp features (fandisk)
#    and a smooth one (kitten), N = 10K, seed 1: the inputs of the benchmark's table;
# 2. renders them with VTK (python3-vtk9, offscreen under xvfb-run): clean | noisy | this
#    package | CGAL bilateral (best) | CGAL jet (best), colored by mean curvature and by the
#    distance to the true surface, plus a close-up of a sharp feature of fandisk;
# 3. plots the scaling benchmark (benchmark/results/scaling/scaling.csv, from
#    benchmark/run_scaling.sh) with gnuplot: time against the number of points.
# 4. copies the accuracy benchmark's plot and averaged table (benchmark/results/quick) into the
#    manual: fig/noise.png and benchmark_table.md.
# Writes doc/Nonlocal_denoising/fig/*.png and doc/Nonlocal_denoising/benchmark_table.md.
set -euo pipefail
cd "$(dirname "$0")/.."
plots_only=0
[ "${1:-}" = "--plots" ] && { plots_only=1; shift; }
noise=${1:-0.02}
fig=doc/Nonlocal_denoising/fig
mkdir -p "$fig"
packages="python3-vtk9 xvfb xauth gnuplot-nox libcgal-demo"
if [ "$(dpkg-query -W -f='${Status}\n' $packages 2>/dev/null | grep -c '^install ok installed')" -ne "$(echo $packages | wc -w)" ]; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq $packages
fi
punet=../shared/data/punet15
if [ "$plots_only" = 0 ]; then
[ -x build/benchmark/accuracy ] || { bash scripts/setup.sh build && cmake --build build -j2 --target accuracy; }
render() { xvfb-run -a -s "-screen 0 2400x1600x24" /usr/bin/python3 scripts/render_figures.py "$@"; }
for shape in fandisk kitten; do
  dump=build/figures/$shape-$noise
  rm -rf "$dump" && mkdir -p "$dump"
  echo "== $shape, noise $noise: running the methods" >&2
  ACCURACY_DUMP_DIR=$dump ./build/benchmark/accuracy "$punet/$shape.off" "$shape" 10000 "$noise" 1 1 > "$dump/metrics.csv"
done
pct=$(awk -v n="$noise" 'BEGIN { printf "%g", 100 * n }')
render build/figures/fandisk-$noise "$fig/fandisk.png" \
  "fandisk, 10K points, noise ${pct}% of the radius (benchmark/accuracy, seed 1)" --azimuth 40 --elevation 25 --zoom 1.25 --point-size 4
render build/figures/fandisk-$noise "$fig/fandisk_closeup.png" \
  "fandisk, close-up: the points within 0.3 of a corner where three sharp edges meet, noise ${pct}%" \
  --azimuth 40 --elevation 25 --crop 0.6,0.64,0.33,0.3 --point-size 7
render build/figures/kitten-$noise "$fig/kitten.png" \
  "kitten, 10K points, noise ${pct}% of the radius (benchmark/accuracy, seed 1)" --azimuth 60 --elevation 10 --zoom 1.2 --point-size 4
fi

scaling=benchmark/results/scaling/scaling.csv
if [ -f "$scaling" ]; then
  # Time against N (log-log), one line per method, of the first mesh and noise; the columns
  # method, N and seconds found by their names (with or without the mesh and noise columns).
  for m in nld-par nld-seq nld-auto bilateral jet; do
    mkdir -p build/figures
    awk -F, -v m="$m" 'NR == 1 { for(i = 1; i <= NF; ++i) c[$i] = i; next }
      !("mesh" in c) || first == "" || $c["mesh"] "," $c["noise"] == first {
        if("mesh" in c && first == "") first = $c["mesh"] "," $c["noise"]
        if($c["method"] == m) print $c["N"], $c["seconds"] }' "$scaling" | sort -n > "build/figures/scaling-$m.dat"
  done
  gnuplot <<EOF
set terminal pngcairo size 720,480 font "sans,11" noenhanced
set output "$fig/scaling.png"
set logscale xy
set xlabel "number of points"
set ylabel "seconds (whole call)"
set key top left
set grid
set title "Time against the number of points (fandisk, 1% noise; benchmark/run_scaling.sh)"
plot "build/figures/scaling-nld-par.dat" w lp lw 2 pt 7 t "this package, Parallel_tag, 3 iterations", \
     "build/figures/scaling-nld-seq.dat" w lp lw 2 pt 5 t "this package, Sequential_tag, 3 iterations", \
     "build/figures/scaling-nld-auto.dat" w lp lw 2 pt 13 t "this package, defaults (iterations by the rule)", \
     "build/figures/scaling-bilateral.dat" w lp lw 2 pt 9 t "CGAL bilateral k=48 x3 + jet normals", \
     "build/figures/scaling-jet.dat" w lp lw 2 pt 11 t "CGAL jet smoothing k=24"
EOF
fi
if [ -f benchmark/results/quick/tables.md ]; then
  cp benchmark/results/quick/noise.png "$fig/noise.png"
  python3 benchmark/doc_table.py benchmark/results/quick doc/Nonlocal_denoising/benchmark_table.md
fi
ls -l "$fig"/*.png >&2
