#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Projects the tiled path (--max-memory) to a larger cloud on R machines, from one measured run.

usage: python3 benchmark/project_scale.py LOG [--points 1e9] [--machines 1,2,4,...] [--fs-gb-per-s 1]
                                            [--max-memory MB] [--at-once 256]

LOG is what `nonlocal_denoise INPUT OUTPUT --max-memory MB` printed (stderr and stdout, not
--quiet) on one machine. The model, each term from LOG:
  - rank 0 alone: the choices (on 32 patches of fixed size: the same time at any size), the
    passes 1-3 (reading and tiles, less the choices: the reads of the file, 2 and one in pass 3
    for each --at-once tiles (Tiling_options::bucket_files_at_once), each taken as an equal
    share) and pass 4 (writing), in proportion to the points;
  - the tiles as many as the points over the measured run's, times its bound over --max-memory
    (each tile's room, less 48 MiB, is the bound's); with a larger bound the halo factor is
    kept too, which overstates the time (larger tiles carry relatively thinner halos);
  - every rank: the tiles, in proportion to the points with their halos (h times the points,
    h as measured: the tiles keep their size under the same memory bound, and the halo its
    width in point spacings on a cloud of the same density for its noise), dealt to the R
    machines; the bucket files the tiles read (56 bytes a point and copy) and the results
    they write (56 bytes a point) go through a file system all machines share, at
    --fs-gb-per-s GB/s in all: the tiles take the longer of their work and that traffic;
  - the temporary files hold 56 bytes a point and copy (the buckets), 56 a point (the results)
    and 40 a halo copy (its normal).
The machines are the measured one (2 cores).
"""
import argparse
import math
import re
import sys


def measured(log):
    text = open(log).read()

    def number(pattern, what):
        m = re.search(pattern, text)
        if not m:
            sys.exit(f"{log}: no {what} (a run of the tiled path, not --quiet?)")
        return float(m.group(1))

    bound = re.search(r"--max-memory (\d+(?:\.\d*)?)", text)
    m = re.search(r"(\d+) points, \d+ skipped \(written as read\), (\d+) tile\(s\), halo \S+ \((\d+) points processed", text)
    if not m:
        sys.exit(f"{log}: no summary line of the tiled path")
    return {
        "bound": float(bound.group(1)) if bound else None,
        "points": int(m.group(1)),
        "tiles": int(m.group(2)),
        "processed": int(m.group(3)),
        "choices": number(r"choices from the data on .*\(([\d.]+) s\)", "choices line"),
        "reading": number(r"reading and tiles ([\d.]+)", "reading time"),
        "denoising": number(r"denoising ([\d.]+)", "denoising time"),
        "writing": number(r"writing ([\d.]+)", "writing time"),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log")
    ap.add_argument("--points", type=float, default=1e9)
    ap.add_argument("--machines", default="1,2,4,8,16,32,64,128,256,1024")
    ap.add_argument("--fs-gb-per-s", type=float, default=1.0)
    ap.add_argument("--max-memory", type=float, default=0, help="MiB (default: the measured run's)")
    ap.add_argument("--at-once", type=int, default=256)
    a = ap.parse_args()
    m = measured(a.log)
    n = m["points"]
    h = m["processed"] / n
    measured_reads = 2 + math.ceil(m["tiles"] / a.at_once)
    read = (m["reading"] - m["choices"]) / n / measured_reads  # s a point and read, passes 1-3, rank 0
    write = m["writing"] / n                    # s a point, pass 4, rank 0
    tile = m["denoising"] / m["processed"]      # s a point with its halo, one machine
    N = a.points
    memory = a.max_memory or m["bound"]
    if m["bound"] is None and a.max_memory:
        sys.exit(f"{a.log}: no --max-memory in the log to scale the tiles from")
    room = (m["bound"] - 48) / (memory - 48) if m["bound"] else 1.
    tiles = max(1., m["tiles"] * N / n * room)
    reads = math.ceil(tiles / a.at_once)
    serial = m["choices"] + N * (read * (2 + reads) + write)
    work = N * h * tile
    traffic = N * (56 * h + 56) / (a.fs_gb_per_s * 1e9)
    print(f"measured: {n} points, {m['tiles']} tiles, halo factor {h:.3f}; choices {m['choices']:.1f} s, "
          f"passes 1-3 {read * measured_reads * 1e6:.2f} us a point ({measured_reads} reads), pass 4 {write * 1e6:.2f} us a point, "
          f"tiles {tile * 1e6:.1f} us a point with its halo ({1 / tile:.0f} points/s)")
    print(f"projected: {N:.3g} points, --max-memory {memory:g}: {tiles:.0f} tiles (pass 3 reads the file {reads} "
          f"time(s), {min(tiles, a.at_once):.0f} files open at once; temporary files {N * (56 * h + 56 + 40 * (h - 1)) / 1e9:.0f} GB); "
          f"rank 0 alone {serial / 3600:.2f} h, "
          f"the tiles' work {work / 3600:.1f} machine-hours, their file traffic {traffic / 3600:.2f} h "
          f"at {a.fs_gb_per_s:g} GB/s")
    print("| machines | hours | speed-up | efficiency | bound by |")
    print("|---|---|---|---|---|")
    one = serial + max(work, traffic)
    for R in (int(x) for x in a.machines.split(",")):
        parallel = max(work / min(R, tiles), traffic)
        t = serial + parallel
        bound = "rank 0's passes" if serial > parallel else ("file traffic" if traffic >= work / min(R, tiles) else "tiles")
        print(f"| {R} | {t / 3600:.2f} | {one / t:.1f} | {one / t / R:.2f} | {bound} |")


if __name__ == "__main__":
    main()
