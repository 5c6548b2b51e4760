#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The full preset at 50K points on the 18 development shapes: the old defaults' baseline.
# tables.md and noise.dat were merged from ten partial runs (the 50K half takes about 3.4 hours),
# whose results.csv files git keeps at commit 8a3415d (benchmark/results/<part>/, with each
# part's run.txt: commit, machine, date). Each part was made by:
#   full_50k_part1  (53a0c39) SIZES=50000 SHAPES="camel casting chair coverrear_Lp cow duck eight elephant elk" bash benchmark/run_accuracy.sh full DIR  (stopped after 4 shapes)
#   full_50k_part2  (9d291ec) SIZES=50000 SHAPES="cow duck eight elephant elk" bash benchmark/run_accuracy.sh full DIR  (stopped after 4 shapes)
#   full_50k_density          NLD_ONLY=1 build/benchmark/accuracy MESH NAME 50000 NOISE 1 1 FILE  (casting chair camel cow duck eight elephant coverrear_Lp at 1/2/3 %; 0.3|E|: NLD_ONLY=paper ... 50000 -0.3 1 0 FILE)
#   groups          (51a56d8) NLD_ONLY=1 build/benchmark/accuracy MESH NAME 50000 NOISE 1 1 FILE  (the same 8 shapes at 2 and 3 %)
#   stopping        (51176a7) the same command and cases
#   full_50k_part3  (51176a7) SIZES=50000 SHAPES="elk fandisk genus3 horse kitten pig star anchor armadillo cross" NOISES=0.03 bash benchmark/run_accuracy.sh full DIR
#   full_50k_part4  (9373741) the same with NOISES=0.02
#   full_50k_part5  (c7217c8) the same with NOISES="0.01 -0.3"
#   full_50k_part6  (b7041d6) SIZES=50000 SHAPES=coverrear_Lp NOISES=-0.3 bash benchmark/run_accuracy.sh full DIR
#   slow_stop       (8579dd5) NLD_ONLY=1 build/benchmark/accuracy MESH NAME 50000 NOISE 1 0 FILE  (18 shapes at 1 %; at 2 % the 9 without groups)
# A later CSV's rows replace an earlier one's (run.txt: which part gives which rows). This
# command merges them again from git (checked: the same tables.md and noise.dat, byte for byte):
cd "$(dirname "$0")/../../.." && python3 benchmark/summarize.py \
  <(git show 8a3415d:benchmark/results/full_50k_part1/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_part2/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_density/results.csv) \
  <(git show 8a3415d:benchmark/results/groups/results.csv) \
  <(git show 8a3415d:benchmark/results/stopping/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_part3/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_part4/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_part5/results.csv) \
  <(git show 8a3415d:benchmark/results/full_50k_part6/results.csv) \
  <(git show 8a3415d:benchmark/results/slow_stop/results.csv) \
  benchmark/results/full_50k
