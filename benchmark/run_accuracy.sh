#!/usr/bin/env bash
# The accuracy comparison against ground truth (the paper's Table 1, and more).
#   bash benchmark/run_accuracy.sh quick|full [output-dir]
# quick: 6 shapes, N = 10K, fewer parameter settings (a few minutes);
# full: the 15 PU-Net test meshes of ../shared/data/punet15 and 3 of CGAL's data meshes,
#       N = 10K and 50K, every setting. Noise: 1%, 2%, 3% of the radius and the paper's 0.3|E|.
# SIZES="10000" (environment) runs only these N (the full preset's 50K half takes hours);
# SHAPES="camel casting" only these meshes; NOISES="0.03 -0.3" only these noise levels
# (-0.3: the paper's 0.3|E|).
# To split a run, give each part its own output
# directory, then run python3 benchmark/summarize.py PART1.csv PART2.csv ... DIR.
# PACKAGE_ONLY=1: only the rows that depend on the package's code (its defaults, sigma given,
# the paper-faithful setting; the rivals' rows do not change with it): after a change to the
# package, python3 benchmark/summarize.py OLD.csv NEW.csv DIR takes the rivals from OLD.csv
# (a later CSV's rows replace an earlier one's for the same size, shape, noise and method).
# Writes results.csv, tables.md, noise.dat/noise.png and run.txt (command, commit, machine).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-quick}
out=${2:-benchmark/results/$preset}
mkdir -p "$out"
[ -x build/benchmark/accuracy ] || bash scripts/setup.sh build
# CGAL's data meshes (libcgal-demo) and gnuplot for the plot.
if [ ! -f /usr/share/doc/libcgal-demo/data.tar.gz ] || ! command -v gnuplot > /dev/null; then
  sudo_cmd=""; [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq libcgal-demo gnuplot-nox
fi
data=build/cgal-data
if [ ! -d "$data/meshes" ]; then
  mkdir -p "$data"
  tar xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$data" --strip-components=1 \
    data/meshes/anchor.off data/meshes/armadillo.off data/meshes/cross.off
fi
punet=../shared/data/punet15
if [ "$preset" = quick ]; then
  shapes="$punet/fandisk.off $punet/kitten.off $punet/casting.off $punet/chair.off $data/meshes/anchor.off $data/meshes/armadillo.off"
  sizes="10000"; q=1
else
  shapes="$(ls $punet/*.off) $data/meshes/anchor.off $data/meshes/armadillo.off $data/meshes/cross.off"
  sizes="10000 50000"; q=0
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
  echo "command: ${PACKAGE_ONLY:+PACKAGE_ONLY=$PACKAGE_ONLY }${SIZES:+SIZES=\"$SIZES\" }${SHAPES:+SHAPES=\"$SHAPES\" }${NOISES:+NOISES=\"$NOISES\" }bash benchmark/run_accuracy.sh $preset $out"
  echo "commit: $(git rev-parse HEAD 2>/dev/null || echo unknown)$(git diff --quiet -- . ':!benchmark/results' ':!doc' ':!README.md' 2>/dev/null || echo ' (with uncommitted changes to the code)')"
  echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "date: $(date -u +%Y-%m-%dT%H:%MZ)"
} > "$out/run.txt"
seed=1
for n in $sizes; do
  for mesh in $shapes; do
    name=$(basename "$mesh" .off)
    for noise in ${NOISES:-0.01 0.02 0.03 -0.3}; do
      echo "== $name N=$n noise=$noise" >&2
      env ${PACKAGE_ONLY:+NLD_ONLY=paper} ./build/benchmark/accuracy "$mesh" "$name" "$n" "$noise" "$seed" "$q" "$csv"
    done
  done
done
python3 benchmark/summarize.py "$csv" "$out"
