#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Generated test meshes for the accuracy benchmark (standard library only).

    python3 benchmark/make_shapes.py OUTDIR [NAME ...]

Writes OUTDIR/NAME.off for each shape (all of them by default) and prints, for each, its
size and its checks. Every mesh is written already normalized as the benchmark normalizes
(benchmark/sampling.h, sampling::normalize: centered on the bounding box of its vertices,
scaled so that the farthest vertex is at distance 1), so that the thicknesses and radii
below are fractions of that final radius 1:

  plate_t02, plate_t05, plate_t10  closed boxes, 1.6 x 1 in plan, 2, 5, 10 % thick
  shell_t05   a hemispherical shell 5 % thick: outer and inner half spheres and the flat rim
              ring joining them, closed
  tube        a torus of minor radius 0.12 (major radius 0.88), closed
  pipe_t05    a straight hollow pipe, outer radius 0.3, wall 5 %, annular end rings, closed
  relief      an open square sheet (a height field) with four smooth bumps 1 to 3 % high
  cube        a cube, each face a fine grid of triangles (the mesh is the exact cube)
  perforated  a plate 10 % thick (5 x 3 square cells in plan) with four circular
              through-holes, the hole walls included, closed

Curved parts are tessellated so that the chord error (the largest distance from a triangle
to the smooth surface, estimated at the centroids and edge midpoints) stays below 1e-4 of
the radius; the checks print it, with the bounding box after normalization, the measured
thickness or radii, whether the mesh is closed (each edge in two triangles of opposite
orientation), the Euler characteristic and the smallest triangle area.
"""
import math, os, sys


class Mesh:
    """An indexed triangle mesh whose vertices are shared through hashable keys."""

    def __init__(self):
        self.points, self.triangles, self.index = [], [], {}

    def vertex(self, key, p):
        i = self.index.get(key)
        if i is None:
            i = self.index[key] = len(self.points)
            self.points.append(tuple(float(c) for c in p))
        return i

    def triangle(self, a, b, c):
        self.triangles.append((a, b, c))


class Region:
    """A triangulated planar region: 2D points by key, counterclockwise triangles of keys."""

    def __init__(self):
        self.xy, self.triangles = {}, []

    def point(self, key, x, y):
        self.xy.setdefault(key, (x, y))
        return key

    def quad(self, a, b, c, d):  # a b c d counterclockwise
        self.triangles += [(a, b, c), (a, c, d)]

    def check(self):
        for t in self.triangles:
            (ax, ay), (bx, by), (cx, cy) = (self.xy[k] for k in t)
            assert (bx - ax) * (cy - ay) - (by - ay) * (cx - ax) > 0, "a clockwise triangle in a region"


def extrude(region, z0, z1, layers, mesh=None):
    """The closed slab region x [z0, z1]: the region on top (normal +z) and below (-z), and
    walls along its boundary split into `layers` rows."""
    mesh = mesh or Mesh()
    region.check()
    def v(key, l):
        x, y = region.xy[key]
        return mesh.vertex((key, "z", l), (x, y, z0 + (z1 - z0) * l / layers))
    for a, b, c in region.triangles:
        mesh.triangle(v(a, layers), v(b, layers), v(c, layers))
        mesh.triangle(v(a, 0), v(c, 0), v(b, 0))
    edges = {(t[i], t[(i + 1) % 3]) for t in region.triangles for i in range(3)}
    for a, b in sorted(edges, key=repr):
        if (b, a) in edges: continue
        # a boundary edge a -> b, the region on its left: the wall faces right
        for l in range(layers):
            B1, A1, A0, B0 = v(b, l + 1), v(a, l + 1), v(a, l), v(b, l)
            mesh.triangle(B1, A1, A0)
            mesh.triangle(B1, A0, B0)
    return mesh


def rectangle(a, b, nx, ny):
    """[-a, a] x [-b, b] as an nx x ny grid of cells."""
    r = Region()
    P = lambda i, j: r.point(("g", i, j), -a + 2 * a * i / nx, -b + 2 * b * j / ny)
    for i in range(nx):
        for j in range(ny):
            r.quad(P(i, j), P(i + 1, j), P(i + 1, j + 1), P(i, j + 1))
    return r


def annulus(r_in, r_out, n, rings, r=None, key="a"):
    """The ring r_in <= |p| <= r_out: n sectors (n a multiple of 4, so that the vertices
    reach the bounding box), `rings` rows."""
    r = r or Region()
    def P(i, l):
        rho, t = r_in + (r_out - r_in) * l / rings, 2 * math.pi * (i % n) / n
        return r.point((key, i % n, l), rho * math.cos(t), rho * math.sin(t))
    for i in range(n):
        for l in range(rings):
            r.quad(P(i, l), P(i, l + 1), P(i + 1, l + 1), P(i + 1, l))
    return r


def perforated_plate(cells_x, cells_y, cell, m, holes, rings):
    """A plate of cells_x x cells_y square cells of side `cell`, each side split in m (even)
    segments; a hole cell (cx, cy, radius) is a ring from the hole's circle (4m points,
    uniform in angle) to the cell's square (4m points, uniform in length, which meet the
    circle's at the diagonals)."""
    assert m % 2 == 0
    r = Region()
    A, B, h = cells_x * cell / 2, cells_y * cell / 2, cell / m
    L = lambda I, J: r.point(("g", I, J), -A + I * h, -B + J * h)
    with_hole = {(cx, cy): rho for cx, cy, rho in holes}
    # the square's perimeter, counterclockwise from the middle of its right side, in steps
    square = []
    x, y = m // 2, 0
    for dx, dy, steps in ((0, 1, m // 2), (-1, 0, m), (0, -1, m), (1, 0, m), (0, 1, m // 2)):
        for _ in range(steps):
            square.append((x, y))
            x, y = x + dx, y + dy
    assert len(square) == 4 * m and (x, y) == (m // 2, 0)
    for cx in range(cells_x):
        for cy in range(cells_y):
            I0, J0 = cx * m, cy * m
            if (cx, cy) not in with_hole:
                for i in range(m):
                    for j in range(m):
                        r.quad(L(I0 + i, J0 + j), L(I0 + i + 1, J0 + j), L(I0 + i + 1, J0 + j + 1), L(I0 + i, J0 + j + 1))
                continue
            rho = with_hole[(cx, cy)]
            ox, oy = -A + (cx + 0.5) * cell, -B + (cy + 0.5) * cell
            def P(i, l):
                i %= 4 * m
                sx, sy = square[i]
                if l == rings: return L(I0 + m // 2 + sx, J0 + m // 2 + sy)
                t = 2 * math.pi * i / (4 * m)
                px, py = ox + rho * math.cos(t), oy + rho * math.sin(t)
                qx, qy = ox + sx * h, oy + sy * h
                s = l / rings
                return r.point(("h", cx, cy, i, l), px + s * (qx - px), py + s * (qy - py))
            for i in range(4 * m):
                for l in range(rings):
                    r.quad(P(i, l), P(i, l + 1), P(i + 1, l + 1), P(i + 1, l))
    return r


def half_sphere(mesh, radius, n, tag, outward):
    """The upper half of an octahedron with faces split in n x n, projected on the sphere of
    the given radius about the origin; its rim is the circle z = 0 (4n vertices)."""
    X, Y, Z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    neg = lambda v: tuple(-c for c in v)
    faces = [(X, Y, Z), (Y, neg(X), Z), (neg(X), neg(Y), Z), (neg(Y), X, Z)]
    def P(a, b, c, i, j):
        key = tuple(a[k] * (n - i - j) + b[k] * i + c[k] * j for k in range(3))
        s = radius / math.sqrt(sum(q * q for q in key))
        return mesh.vertex((tag, key), tuple(q * s for q in key))
    for a, b, c in faces:
        for i in range(n):
            for j in range(n - i):
                tris = [(P(a, b, c, i, j), P(a, b, c, i + 1, j), P(a, b, c, i, j + 1))]
                if i + j < n - 1:
                    tris.append((P(a, b, c, i + 1, j), P(a, b, c, i + 1, j + 1), P(a, b, c, i, j + 1)))
                for t in tris:
                    mesh.triangle(*(t if outward else (t[0], t[2], t[1])))
    rim = [k for k in mesh.index if k[0] == tag and k[1][2] == 0]
    return sorted(rim, key=lambda k: math.atan2(k[1][1], k[1][0]))


def shell(thickness, n, rings):
    mesh = Mesh()
    r_out = 2 / math.sqrt(5)  # the rim is the farthest from the bounding box center (0, 0, r_out / 2)
    r_in = r_out - thickness
    outer = half_sphere(mesh, r_out, n, "outer", True)
    inner = half_sphere(mesh, r_in, n, "inner", False)
    assert [k[1] for k in outer] == [k[1] for k in inner]
    # the flat rim between them, facing -z
    def V(i, l):
        key = outer[i % len(outer)][1]
        if l == 0: return mesh.index[("inner", key)]
        if l == rings: return mesh.index[("outer", key)]
        s = (r_in + (r_out - r_in) * l / rings) / math.hypot(key[0], key[1])
        return mesh.vertex(("rim", key, l), (key[0] * s, key[1] * s, 0.0))
    for i in range(len(outer)):
        for l in range(rings):
            a, b, c, d = V(i, l), V(i, l + 1), V(i + 1, l + 1), V(i + 1, l)  # counterclockwise from +z
            mesh.triangle(a, c, b)
            mesh.triangle(a, d, c)
    return mesh, lambda p: min(abs(math.dist(p, (0, 0, 0)) - r_out), abs(math.dist(p, (0, 0, 0)) - r_in), abs(p[2]))


def torus(major, minor, nu, nv):
    mesh = Mesh()
    def V(i, j):
        u, w = 2 * math.pi * (i % nu) / nu, 2 * math.pi * (j % nv) / nv
        rho = major + minor * math.cos(w)
        return mesh.vertex((i % nu, j % nv), (rho * math.cos(u), rho * math.sin(u), minor * math.sin(w)))
    for i in range(nu):
        for j in range(nv):
            a, b, c, d = V(i, j), V(i + 1, j), V(i + 1, j + 1), V(i, j + 1)
            mesh.triangle(a, b, c)
            mesh.triangle(a, c, d)
    return mesh, lambda p: abs(math.hypot(math.hypot(p[0], p[1]) - major, p[2]) - minor)


BUMPS = [(-0.25, -0.2, 0.03, 0.12), (0.25, 0.15, 0.02, 0.08), (-0.1, 0.35, 0.01, 0.06), (0.35, -0.3, 0.015, 0.1)]


def height(x, y):
    return sum(A * math.exp(-((x - bx) ** 2 + (y - by) ** 2) / (2 * w * w)) for bx, by, A, w in BUMPS)


def relief(n):
    mesh = Mesh()
    s = math.sqrt((1 - 0.015 ** 2) / 2)  # corners at distance ~1 from the box center (z ~ 0.015)
    V = lambda i, j: mesh.vertex((i, j), (-s + 2 * s * i / n, -s + 2 * s * j / n, height(-s + 2 * s * i / n, -s + 2 * s * j / n)))
    for i in range(n):
        for j in range(n):
            a, b, c, d = V(i, j), V(i + 1, j), V(i + 1, j + 1), V(i, j + 1)
            if (i + j) % 2: mesh.triangle(a, b, c); mesh.triangle(a, c, d)
            else: mesh.triangle(a, b, d); mesh.triangle(b, c, d)
    return mesh


def box_half_extents(ratio, thickness):
    """Half extents (a, b, c) of a box with plan a : b = ratio, 2c = thickness, and corner
    distance sqrt(a^2 + b^2 + c^2) = 1."""
    c = thickness / 2
    b = math.sqrt((1 - c * c) / (1 + ratio * ratio))
    return ratio * b, b, c


def plate(thickness):
    a, b, c = box_half_extents(1.6, thickness)
    nx, ny = 64, 40
    layers = max(1, round(2 * c / (2 * a / nx)))
    return extrude(rectangle(a, b, nx, ny), -c, c, layers), None


def cube(n):
    a = 1 / math.sqrt(3)
    return extrude(rectangle(a, a, n, n), -a, a, n), None


def pipe(r_out, wall, n, rings, layers):
    h = math.sqrt(1 - r_out * r_out)
    r_in = r_out - wall
    mesh = extrude(annulus(r_in, r_out, n, rings), -h, h, layers)
    return mesh, lambda p: min(abs(math.hypot(p[0], p[1]) - r_out), abs(math.hypot(p[0], p[1]) - r_in), abs(abs(p[2]) - h))


def perforated():
    cells_x, cells_y, thickness = 5, 3, 0.1
    a, b, c = box_half_extents(cells_x / cells_y, thickness)
    cell = 2 * a / cells_x
    holes = [(1, 1, 0.36 * cell), (3, 1, 0.36 * cell), (2, 0, 0.2 * cell), (2, 2, 0.2 * cell)]
    region = perforated_plate(cells_x, cells_y, cell, 40, holes, 8)
    mesh = extrude(region, -c, c, 8)
    centers = [(-a + (cx + 0.5) * cell, -b + (cy + 0.5) * cell, rho) for cx, cy, rho in holes]
    def dist(p):
        d = min(abs(abs(p[2]) - c), abs(abs(p[0]) - a), abs(abs(p[1]) - b))
        return min([d] + [abs(math.hypot(p[0] - x, p[1] - y) - rho) for x, y, rho in centers])
    return mesh, dist, centers


def normalize(points):
    """sampling::normalize: the center of the bounding box, the farthest vertex at 1."""
    lo = [min(p[k] for p in points) for k in range(3)]
    hi = [max(p[k] for p in points) for k in range(3)]
    c = [(lo[k] + hi[k]) / 2 for k in range(3)]
    r = max(math.dist(p, c) for p in points)
    return [tuple((p[k] - c[k]) / r for k in range(3)) for p in points], c, r


def write_off(path, mesh):
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(mesh.points), len(mesh.triangles)))
        f.write("".join("%.10g %.10g %.10g\n" % p for p in mesh.points))
        f.write("".join("3 %d %d %d\n" % t for t in mesh.triangles))


def topology(mesh):
    directed = {}
    for t in mesh.triangles:
        for i in range(3):
            e = (t[i], t[(i + 1) % 3])
            directed[e] = directed.get(e, 0) + 1
    undirected = {tuple(sorted(e)) for e in directed}
    duplicated = sum(1 for n in directed.values() if n > 1)
    boundary = sum(1 for e in directed if (e[1], e[0]) not in directed)
    used = {v for t in mesh.triangles for v in t}
    chi = len(used) - len(undirected) + len(mesh.triangles)
    return duplicated, boundary, chi, len(used) == len(mesh.points)


def chord_error(mesh, dist):
    worst = 0.0
    for t in mesh.triangles:
        a, b, c = (mesh.points[i] for i in t)
        for w in ((1 / 3, 1 / 3, 1 / 3), (0.5, 0.5, 0), (0, 0.5, 0.5), (0.5, 0, 0.5)):
            p = tuple(w[0] * a[k] + w[1] * b[k] + w[2] * c[k] for k in range(3))
            worst = max(worst, dist(p))
    return worst


def volume(mesh):
    """The signed volume (positive when the triangles face outward)."""
    v = 0.0
    for t in mesh.triangles:
        a, b, c = (mesh.points[i] for i in t)
        v += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6
    return v


def min_area(mesh):
    def area(t):
        a, b, c = (mesh.points[i] for i in t)
        u, v = [b[k] - a[k] for k in range(3)], [c[k] - a[k] for k in range(3)]
        x = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        return 0.5 * math.sqrt(sum(q * q for q in x))
    return min(area(t) for t in mesh.triangles)


def build(name):
    """(mesh, distance to the smooth shape or None if the mesh is exact, closed?, a measure)"""
    if name.startswith("plate_t"):
        mesh, dist = plate(int(name[7:]) / 100)
        return mesh, dist, True, lambda P: "thickness %.5f" % (max(p[2] for p in P) - min(p[2] for p in P))
    if name == "cube":
        mesh, dist = cube(48)
        return mesh, dist, True, lambda P: "side %.5f" % (max(p[0] for p in P) - min(p[0] for p in P))
    if name.startswith("shell_t"):
        mesh, dist = shell(int(name[7:]) / 100, 160, 4)
        def measure(P):
            zc = min(p[2] for p in P)  # the rim plane; the spheres' center is on it
            d = [math.dist(p, (0, 0, zc)) for p in P if p[2] > zc + 1e-9]
            return "outer radius %.5f, inner %.5f, thickness %.5f" % (max(d), min(d), max(d) - min(d))
        return mesh, dist, True, measure
    if name == "tube":
        mesh, dist = torus(0.88, 0.12, 720, 192)
        return mesh, dist, True, lambda P: "minor radius %.5f, outer radius %.5f" % (
            (max(p[2] for p in P) - min(p[2] for p in P)) / 2, max(math.hypot(p[0], p[1]) for p in P))
    if name == "pipe_t05":
        mesh, dist = pipe(0.3, 0.05, 384, 4, 128)
        def measure(P):
            rho = [math.hypot(p[0], p[1]) for p in P]
            return "outer radius %.5f, inner %.5f, wall %.5f, length %.5f" % (
                max(rho), min(rho), max(rho) - min(rho), max(p[2] for p in P) - min(p[2] for p in P))
        return mesh, dist, True, measure
    if name == "relief":
        mesh = relief(400)
        return mesh, lambda p: abs(p[2] - height(p[0], p[1])), False, lambda P: "highest bump %.5f above the flat sheet" % (
            max(p[2] for p in P) - min(p[2] for p in P))
    if name == "perforated":
        mesh, dist, centers = perforated()
        return mesh, dist, True, lambda P: "thickness %.5f, hole radii %s" % (
            max(p[2] for p in P) - min(p[2] for p in P), " ".join("%.4f" % rho for _, _, rho in centers))
    raise SystemExit("make_shapes.py: unknown shape " + name)


NAMES = ["plate_t02", "plate_t05", "plate_t10", "shell_t05", "tube", "pipe_t05", "relief", "cube", "perforated"]


def main():
    if len(sys.argv) < 2: sys.exit(__doc__)
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for name in sys.argv[2:] or NAMES:
        mesh, dist, closed, measure = build(name)
        # chord error on the shape as built, then the benchmark's normalization written out
        chord = chord_error(mesh, dist) if dist else 0.0
        points, center, radius = normalize(mesh.points)
        mesh.points = points
        duplicated, boundary, chi, all_used = topology(mesh)
        assert duplicated == 0 and all_used, name + ": not a manifold triangle mesh"
        assert (boundary == 0) == closed, name + ": closed %s expected" % closed
        assert not closed or volume(mesh) > 0, name + ": triangles facing inward"
        path = os.path.join(out, name + ".off")
        write_off(path, mesh)
        lo = [min(p[k] for p in points) for k in range(3)]
        hi = [max(p[k] for p in points) for k in range(3)]
        print("%s: %d vertices, %d triangles, %.1f MB; %s (%d boundary edges%s), Euler characteristic %d; "
              "smallest triangle %.2g; chord error %.2g (x 1/%.9f); normalized box [%.4f %.4f] x [%.4f %.4f] x [%.4f %.4f]; %s"
              % (name, len(points), len(mesh.triangles), os.path.getsize(path) / 1e6, "closed" if closed else "open",
                 boundary, ", volume %.4f" % volume(mesh) if closed else "", chi, min_area(mesh), chord / radius, radius, lo[0], hi[0], lo[1], hi[1], lo[2], hi[2], measure(points)))
        assert chord / radius < 1e-4, name + ": chord error too large"


if __name__ == "__main__":
    main()
