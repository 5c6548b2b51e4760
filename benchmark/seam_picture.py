#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The per-point error of a tiled run with the tile borders drawn, from the CSV of
benchmark/tile_seams (x,y,z,err_whole,err_tiled,border):
    python3 benchmark/seam_picture.py POINTS.csv OUT.png [view: xy|xz|yz]
Two panels side by side, the cloud seen along the remaining axis (the nearest point per
pixel): left the whole-cloud call's error, right the tiled run's, both as distance to the
mesh in sigma (dark blue 0 to yellow >= 0.75, 2 x 2 pixels a point); the points within 0.1 r of a tile border are
drawn black on the right, so that the borders show as lines. Standard library only."""
import csv, struct, sys, zlib

def colormap(t):
    # dark blue -> teal -> yellow, t in [0, 1]
    t = max(0.0, min(1.0, t))
    stops = [(0.0, (20, 20, 90)), (0.5, (30, 150, 140)), (1.0, (250, 230, 40))]
    for (a, ca), (b, cb) in zip(stops, stops[1:]):
        if t <= b:
            u = (t - a) / (b - a)
            return tuple(int(ca[i] + u * (cb[i] - ca[i])) for i in range(3))
    return stops[-1][1]

def write_png(path, width, height, rows):
    raw = b"".join(b"\x00" + bytes(r) for r in rows)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))

def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    view = sys.argv[3] if len(sys.argv) > 3 else "xy"
    axes = {"xy": (0, 1, 2), "xz": (0, 2, 1), "yz": (1, 2, 0)}[view]
    pts = []
    with open(sys.argv[1]) as f:
        for row in csv.DictReader(f):
            c = (float(row["x"]), float(row["y"]), float(row["z"]))
            pts.append((c[axes[0]], c[axes[1]], c[axes[2]], float(row["err_whole"]), float(row["err_tiled"]), float(row["border"])))
    size = 600
    lo_u = min(p[0] for p in pts); hi_u = max(p[0] for p in pts)
    lo_v = min(p[1] for p in pts); hi_v = max(p[1] for p in pts)
    scale = (size - 20) / max(hi_u - lo_u, hi_v - lo_v)
    width, height = 2 * size, size
    image = [[255] * (3 * width) for _ in range(height)]
    depth = [[-1e30] * width for _ in range(height)]
    for u, v, w, ew, et, b in pts:
        px = int(10 + (u - lo_u) * scale)
        py = int(size - 10 - (v - lo_v) * scale)
        for panel, e in ((0, ew), (1, et)):
            color = (0, 0, 0) if panel == 1 and b < 0.1 else colormap(e / 0.75)
            for dx in (0, 1):
                for dy in (0, 1):
                    x, y = px + dx + panel * size, py + dy
                    if panel * size <= x < (panel + 1) * size and 0 <= y < height and w > depth[y][x]:
                        depth[y][x] = w
                        image[y][3 * x:3 * x + 3] = color
    write_png(sys.argv[2], width, height, image)
    print("seam_picture.py: wrote", sys.argv[2])

if __name__ == "__main__":
    main()
