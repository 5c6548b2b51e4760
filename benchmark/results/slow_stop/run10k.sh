#!/usr/bin/env bash
cd "$(dirname "$0")/../../.."
P=../shared/data/punet15; D=build/cgal-data/meshes
out=${1:-benchmark/results/slow_stop/results10k.csv}
echo "shape,N,noise_arg,sigma,method,setting,is_default,chamfer_1e4,p2m_1e4,p2m2_1e4,max_disp_1e4,avg_disp_1e4,normal_err_deg,seconds,t_ms,t_d,nonfinite" > $out
path() { case $1 in anchor|armadillo|cross) echo $D/$1.off;; *) echo $P/$1.off;; esac; }
for nz in 0.03 0.02 0.01; do
for s in camel casting chair coverrear_Lp cow duck eight elephant elk fandisk genus3 horse kitten pig star anchor armadillo cross; do
  NLD_ONLY=1 build/benchmark/accuracy $(path $s) $s 10000 $nz 1 0 $out > /dev/null 
done; echo "$nz done $(date +%T)"; done
