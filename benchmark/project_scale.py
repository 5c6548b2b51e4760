#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Projects the tiled path (--max-memory) to a larger cloud on R machines, from one measured run.

usage: python3 benchmark/project_scale.py LOG [--points 1e9] [--machines 1,2,4,...] [--fs-gb-per-s 1]

LOG is what `nonlocal_denoise INPUT OUTPUT --max-memory MB` printed (stderr and stdout, not
--quiet) on one machine. The model, each term from LOG:
  - rank 0 alone: the choices (on 32 patches of fixed size: the same time at any size), the
    passes 1-3 (reading and tiles, less the choices) and pass 4 (writing), both in proportion
    to the points;
  - every rank: the tiles, in proportion to the points with their halos (h times the points,
    h as measured: the tiles keep their size under the same memory bound, and the halo its
    width in point spacings on a cloud of the same density for its noise), dealt to the R
    machines; the bucket files the tiles read (56 bytes a point and copy) and the results
    they write (56 bytes a point) go through a file system all machines share, at
    --fs-gb-per-s GB/s in all: the tiles take the longer of their work and that traffic;
  - pass 2 keeps one open file and a 64 KiB buffer per tile.
The machines are the measured one (2 cores).
"""
import argparse
import re
import sys


def measured(log):
    text = open(log).read()

    def number(pattern, what):
        m = re.search(pattern, text)
        if not m:
            sys.exit(f"{log}: no {what} (a run of the tiled path, not --quiet?)")
        return float(m.group(1))

    m = re.search(r"(\d+) points, \d+ skipped \(written as read\), (\d+) tile\(s\), halo \S+ \((\d+) points processed", text)
    if not m:
        sys.exit(f"{log}: no summary line of the tiled path")
    return {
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
    a = ap.parse_args()
    m = measured(a.log)
    n = m["points"]
    h = m["processed"] / n
    passes = (m["reading"] - m["choices"]) / n  # s a point, passes 1-3, rank 0
    write = m["writing"] / n                    # s a point, pass 4, rank 0
    tile = m["denoising"] / m["processed"]      # s a point with its halo, one machine
    N = a.points
    tiles = m["tiles"] * N / n
    serial = m["choices"] + N * (passes + write)
    work = N * h * tile
    traffic = N * (56 * h + 56) / (a.fs_gb_per_s * 1e9)
    print(f"measured: {n} points, {m['tiles']} tiles, halo factor {h:.3f}; choices {m['choices']:.1f} s, "
          f"passes 1-3 {passes * 1e6:.2f} us a point, pass 4 {write * 1e6:.2f} us a point, "
          f"tiles {tile * 1e6:.1f} us a point with its halo ({1 / tile:.0f} points/s)")
    print(f"projected: {N:.3g} points, {tiles:.0f} tiles (pass 2: {tiles:.0f} open files, "
          f"{tiles * 64 / 1024:.0f} MiB of buffers); rank 0 alone {serial / 3600:.2f} h, "
          f"the tiles' work {work / 3600:.1f} machine-hours, their file traffic {traffic / 3600:.2f} h "
          f"at {a.fs_gb_per_s:g} GB/s")
    print("| machines | hours | speed-up | efficiency | bound by |")
    print("|---|---|---|---|---|")
    one = serial + max(work, traffic)
    for R in (int(x) for x in a.machines.split(",")):
        parallel = max(work / min(R, tiles), traffic)
        t = serial + parallel
        bound = "rank 0's passes" if serial > parallel else ("file traffic" if traffic >= work / R else "tiles")
        print(f"| {R} | {t / 3600:.2f} | {one / t:.1f} | {one / t / R:.2f} | {bound} |")


if __name__ == "__main__":
    main()
