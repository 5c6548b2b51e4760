#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The roofline of the package's default call, stage by stage (benchmark/run_scaling.sh).

    python3 benchmark/roofline.py scaling.csv machine.csv      (a Markdown table to stdout)

scaling.csv: benchmark/run_scaling.sh's rows (the nld-auto and nld-auto-seq rows are used);
machine.csv: one line of benchmark/machine_peak (threads, double Gflop/s, float Gflop/s, GB/s),
measured on the same machine with the package's compiler flags (x86-64's SSE2, no -march).

For each stage: the floating-point operations (double or single precision, each against its
own peak) and the bytes of main memory per point that the algorithm as written performs (counted from the code, below; an exp() counts as 20 operations,
a square root or a division as 1), their time at the machine's peak (double precision, every
vector lane busy) and at its memory bandwidth, and the measured time over the larger of the
two: how far the stage is from the machine's limit. The counts are estimates of the work, not
measurements (no hardware counters here); what they show is the order of the gap.
"""
import csv
import sys

EXP = 20  # operations of one exp()


def graph_width(k):
    # internal/denoise.h: the graph holds 2 k_min = 48 neighbors, k_max = 96 when k > 30.
    return 96 if 16 * k > 10 * 48 else 48


def stages(k, K, C=48, M=9, rotations=2):
    """(name, CSV column, double-precision flops a point, single-precision flops a point,
    bytes a point) of the default call, per pass."""
    nodes = M * M
    jet = 89 * k + 400  # internal/jet_fitting.h fit_jet(): 3 dots, the 21 products and 6 of b, per neighbor; LDLT 6x6
    return [
        # The noise measured on its sample (k-NN at two scales: not counted), then
        # Orthogonal_k_neighbor_search: about 3 K points' distances (8 operations) a query;
        # the row of K indices written.
        ("noise, choices and neighbors (k-d tree, K-NN)", "t_neighbors", 3 * K * 8, 0, 4 * K + 24 + 4),
        # CGAL's jet normals: PCA of k points (18 k), the 6 monomials by pow() (6 EXP k), the
        # least-squares fit by SVD of a k x 6 matrix (about 2 k 6^2 for its QR, twice);
        # mst_orient_normals (its own k-d tree and Riemannian graph) and the thin-part test:
        # graph work, not counted.
        ("CGAL normals (jet k, MST) and thin-part test", "t_normals", 18 * k + 6 * EXP * k + 4 * k * 36, 0, 4 * K + 48),
        ("iterations: jets (normals, curvatures)", "t_jets", jet, 0, 4 * K + 72),
        # internal/intensity.h: per neighbor a distance and a projection (16), then the three
        # weights with two exp() (24 + 2 EXP).
        ("iterations: intensities (Eq. 3)", "t_intensities", k * (40 + 2 * EXP), 0, 4 * k + 40),
        # internal/grids.h build_grid(): per neighbor within the grid's reach (at most K) the
        # projection (22), the 3 x 3 block's distances (9 x 5), about pi hits, each a Gaussian
        # by gaussian_exp() (a polynomial, 13) and the two sums (5); per node the ratio (4).
        ("iterations: grids", "t_grids", K * (22 + 45 + 3.14 * 18) + 4 * nodes, 0, 4 * K + 2 * nodes + 48),
        # internal/update.h: C candidates, each grid decoded (2 a node) and compared in each
        # rotation (5 a node: difference, weighted square, two sums), in float (SSE2, four
        # lanes: against the float peak); a weight by exp(), in double.
        ("iterations: similarity and update (Eq. 1-2)", "t_update", C * EXP, C * (2 * nodes + rotations * 5 * nodes),
         4 * C + 2 * nodes + 48),
        # The jets at the denoised points, then mst_orient_normals again (not counted).
        ("final normals (jets, MST)", "t_final", jet, 0, 4 * K + 72),
    ]


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    line = open(sys.argv[2]).read().split(",")
    threads, gflops, gflops_float, gbs = int(line[0]), float(line[1]), float(line[2]), float(line[3])
    out = sys.stdout
    out.write("Roofline of the default call (`benchmark/roofline.py`): this machine, %d threads, measured by "
              "`benchmark/machine_peak` with the package's flags (SSE2): %.1f Gflop/s in double precision "
              "(%.1f in float), %.1f GB/s (STREAM triad). Per stage: estimated operations and bytes of main "
              "memory (counted from the code, see the script), the time they take at the peak (of their "
              "precision: the similarity is in float) and at that "
              "bandwidth, and the measured time over the larger (x the limit). The iterations' stages are "
              "summed over the iterations; the mean shift (off by default) and SURE's twin (where SURE "
              "decides) are not counted.\n\n" % (threads, gflops, gflops_float, gbs))
    out.write("| mesh | noise | N | run | stage | measured s | Gflop | GB | s at peak | s at bandwidth | x the limit |\n")
    out.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
    for r in rows:
        if r["method"] not in ("nld-auto", "nld-auto-seq") or not r.get("t_update"):
            continue
        n = int(r["N"])
        k = int(float(r["k"]))
        its = int(float(r["iterations"]))
        K = graph_width(k)
        # Sequential_tag: one core's peak and bandwidth.
        share = 1.0 / threads if r["method"].endswith("-seq") else 1.0
        total_t, total_limit = 0.0, 0.0
        for name, col, flops, flops_float, nbytes in stages(k, K):
            passes = its if col in ("t_jets", "t_intensities", "t_grids", "t_update") else 1
            t = float(r[col])
            gf = (flops + flops_float) * n * passes * 1e-9
            gb = nbytes * n * passes * 1e-9
            t_peak = (flops / gflops + flops_float / gflops_float) * n * passes * 1e-9 / share
            t_bw = gb / (gbs * share)
            limit = max(t_peak, t_bw)
            total_t += t
            total_limit += limit
            out.write("| %s | %s | %d | %s | %s | %.2f | %.2f | %.2f | %.3f | %.3f | %.0f |\n" % (
                r["mesh"], r["noise"], n, r["method"], name, t, gf, gb, t_peak, t_bw, t / limit if limit > 0 else 0))
        out.write("| %s | %s | %d | %s | **these stages** (%d iterations, k = %d, K = %d; limit %.3f s) | %.2f | | | | | %.0f |\n" % (
            r["mesh"], r["noise"], n, r["method"], its, k, K, total_limit, total_t, total_t / total_limit))
    out.write("\n")


if __name__ == "__main__":
    main()
