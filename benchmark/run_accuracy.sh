#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The accuracy comparison against ground truth (the paper's Table 1, and more).
#   bash benchmark/run_accuracy.sh quick|full|dev|test [output-dir]
#
# The development and test sets (dev, test), fixed before any tuning:
#   dev:  the 15 PU-Net meshes of ../shared/data/punet15, CGAL's anchor, armadillo and cross,
#         and the generated plate_t05, shell_t03, shell_t08, tube, relief and cube (24 shapes);
#   test: CGAL's bunny00, boeing, couplingdown, dragknob, femur, hand, helmet, knot1, nefertiti,
#         pinion, rotor and triceratops, and the generated plate_t02, plate_t10, shell_t05,
#         pipe_t05 and perforated (17 shapes).
# The rule: the package's defaults may be tuned on dev; test is never tuned on, only reported.
# CGAL's meshes come from libcgal-demo's data.tar.gz (into build/cgal-data), the generated ones
# from benchmark/make_shapes.py (into build/generated).
# dev, test: N = 10K and 50K; the rivals a user could pick, each swept so that the best
# setting per shape can be taken (accuracy with ACCURACY_RIVALS=tuned): CGAL jet k = 12, 24,
# 48, 96 (above 20K: 24, 48, 96, 192), CGAL bilateral (sharpness 25) k = 24, 48, 96 (above
# 20K: 48, 96) x 1, 3, 6 iterations, PCL MovingLeastSquares radius 0.03 to 0.2 (when built
# with PCL); the package's defaults, sigma given and paper-faithful (3 iterations, M = 9).
# RIVALS_ONLY=1: only the noisy input and the rivals' rows (computed once, kept in
# benchmark/results/dev and benchmark/results/test); PACKAGE_ONLY=1 then gives the package's
# rows after each change, summarized against them with
#   python3 benchmark/summarize.py --tuned benchmark/results/test/rivals_10k.csv NEW.csv DIR
# (--tuned: the tables of the defaults against the best tuned rival per shape).
#
# quick: 6 shapes, N = 10K, fewer parameter settings (a few minutes);
# full: the 15 PU-Net test meshes of ../shared/data/punet15 and 3 of CGAL's data meshes,
#       N = 10K and 50K, every setting. Noise: 1%, 2%, 3% of the radius and the paper's 0.3|E|.
# SIZES="10000" (environment) runs only these N (the full preset's 50K half takes hours);
# SHAPES="camel casting" only these meshes; NOISES="0.03 -0.3" only these noise levels
# (-0.3: the paper's 0.3|E|).
# To split a run, give each part its own output
# directory, then run python3 benchmark/summarize.py PART1.csv PART2.csv ... DIR.
# PACKAGE_ONLY=defaults: only the defaults' rows.
# PACKAGE_ONLY=1 (any preset): only the rows that depend on the package's code (its defaults, sigma given,
# the paper-faithful setting; the rivals' rows do not change with it): after a change to the
# package, python3 benchmark/summarize.py OLD.csv NEW.csv DIR takes the rivals from OLD.csv
# (a later CSV's rows replace an earlier one's for the same size, shape, noise and method).
# Writes results.csv, tables.md, noise.dat/noise.png and run.txt (command, commit, machine).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-quick}
out=${2:-benchmark/results/$preset}
mkdir -p "$out"
bin=${BUILD:-build} # BUILD=DIR: the accuracy program of another build
[ -x "$bin/benchmark/accuracy" ] || { bash scripts/setup.sh "$bin" && cmake --build "$bin" -j2 --target accuracy; }
# CGAL's data meshes (libcgal-demo) and gnuplot for the plot.
if [ ! -f /usr/share/doc/libcgal-demo/data.tar.gz ] || ! command -v gnuplot > /dev/null; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq libcgal-demo gnuplot-nox
fi
data=build/cgal-data
generated=build/generated
cgal_meshes="anchor armadillo cross bunny00 boeing couplingdown dragknob femur hand helmet knot1 nefertiti pinion rotor triceratops"
for m in $cgal_meshes; do
  if [ ! -f "$data/meshes/$m.off" ]; then
    mkdir -p "$data"
    tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$data" --strip-components=1 "data/meshes/$m.off"
  fi
done
punet=../shared/data/punet15
cgal() { for m in "$@"; do echo "$data/meshes/$m.off"; done; }
gen() {
  for m in "$@"; do
    [ -f "$generated/$m.off" ] || python3 benchmark/make_shapes.py "$generated" "$m" >&2
    echo "$generated/$m.off"
  done
}
rival_set=""
case "$preset" in
  quick)
    shapes="$punet/fandisk.off $punet/kitten.off $punet/casting.off $punet/chair.off $data/meshes/anchor.off $data/meshes/armadillo.off"
    sizes="10000"; q=1 ;;
  full)
    shapes="$(ls $punet/*.off) $data/meshes/anchor.off $data/meshes/armadillo.off $data/meshes/cross.off"
    sizes="10000 50000"; q=0 ;;
  dev)
    shapes="$(ls $punet/*.off) $(cgal anchor armadillo cross) $(gen plate_t05 shell_t03 shell_t08 tube relief cube)"
    sizes="10000 50000"; q=0; rival_set=tuned ;;
  test)
    shapes="$(cgal bunny00 boeing couplingdown dragknob femur hand helmet knot1 nefertiti pinion rotor triceratops) $(gen plate_t02 plate_t10 shell_t05 pipe_t05 perforated)"
    sizes="10000 50000"; q=0; rival_set=tuned ;;
  *) echo "run_accuracy.sh: the preset is quick, full, dev or test" >&2; exit 2 ;;
esac
if [ -n "${PACKAGE_ONLY:-}" ] && [ -n "${RIVALS_ONLY:-}" ]; then
  echo "run_accuracy.sh: PACKAGE_ONLY and RIVALS_ONLY exclude each other" >&2; exit 2
fi
sizes=${SIZES:-$sizes}
if [ -n "${SHAPES:-}" ]; then
  kept=""
  for mesh in $shapes; do
    case " $SHAPES " in *" $(basename "$mesh" .off) "*) kept="$kept $mesh" ;; esac
  done
  shapes=$kept
fi
csv="$out/results.csv"
echo "shape,N,noise_arg,sigma,method,setting,is_default,chamfer_1e4,p2m_1e4,p2m2_1e4,max_disp_1e4,avg_disp_1e4,normal_err_deg,seconds,t_ms,t_d,nonfinite" > "$csv"
{
  echo "command: ${PACKAGE_ONLY:+PACKAGE_ONLY=$PACKAGE_ONLY }${RIVALS_ONLY:+RIVALS_ONLY=$RIVALS_ONLY }${SIZES:+SIZES=\"$SIZES\" }${SHAPES:+SHAPES=\"$SHAPES\" }${NOISES:+NOISES=\"$NOISES\" }bash benchmark/run_accuracy.sh $preset $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- . ':!benchmark/results' ':!doc' ':!README.md' 2>/dev/null || echo ' (with uncommitted changes to the code)')"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
} > "$out/run.txt"
seed=1
# PACKAGE_ONLY=defaults: the defaults' rows alone (the quickest check of a change); else with sigma given and paper-faithful.
only=$([ "${PACKAGE_ONLY:-}" = defaults ] && echo defaults || echo paper)
for n in $sizes; do
  for mesh in $shapes; do
    name=$(basename "$mesh" .off)
    for noise in ${NOISES:-0.01 0.02 0.03 -0.3}; do
      echo "== $name N=$n noise=$noise" >&2
      start=$SECONDS
      env ${PACKAGE_ONLY:+NLD_ONLY=$only} ${RIVALS_ONLY:+RIVALS_ONLY=1} ${rival_set:+ACCURACY_RIVALS=$rival_set} "$bin/benchmark/accuracy" "$mesh" "$name" "$n" "$noise" "$seed" "$q" "$csv"
      echo "   $((SECONDS - start)) s" >&2
    done
  done
done
python3 benchmark/summarize.py ${rival_set:+--tuned} "$csv" "$out"
