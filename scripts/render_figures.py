#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Renders the point clouds that `accuracy` dumps (ACCURACY_DUMP_DIR) side by side with VTK.

    render_figures.py DUMP_DIR OUT.png TITLE [--azimuth A] [--elevation E] [--zoom Z]
                      [--crop X,Y,Z,R] [--size PIXELS] [--point-size PIXELS]

Columns: the clean sample, the noisy input, this package with its defaults, and the best
setting (lowest point-to-mesh error on this input) of CGAL::bilateral_smooth_point_set and of
CGAL::jet_smooth_point_set. Rows: colored by mean curvature (the same estimator for every
column, see benchmark/accuracy.cpp), and by the distance to the true surface. Each row has
one color range for all its columns. --crop keeps the points within R of (X,Y,Z) (a
close-up). Needs python3-vtk9 and a display (run under xvfb-run).
"""
import argparse
import csv
import os
import sys

import vtk


def read_runs(directory):
    runs = []
    with open(os.path.join(directory, "runs.csv")) as f:
        for row in csv.reader(f):
            runs.append({"index": int(row[0]), "method": row[1], "setting": row[2],
                         "is_default": row[3] == "1", "p2m": float(row[4])})
    return runs


def pick_columns(runs):
    """(label, run) per column; raises if a method is missing from the dump."""
    def only(method, default=None):
        rows = [r for r in runs if r["method"] == method and (default is None or r["is_default"] == default)]
        if not rows:
            sys.exit("render_figures: no run of '%s' in runs.csv" % method)
        return min(rows, key=lambda r: r["p2m"])
    cols = [("clean sample", only("clean sample")), ("noisy input", only("noisy input")),
            ("this package (defaults)", only("NLD (this package, defaults)", True)),
            ("CGAL bilateral (best)", only("CGAL bilateral_smooth_point_set")),
            ("CGAL jet (best)", only("CGAL jet_smooth_point_set"))]
    return cols


def read_cloud(directory, index):
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(os.path.join(directory, "run%d.vtk" % index))
    reader.ReadAllScalarsOn()
    reader.Update()
    return reader.GetOutput()


def crop(poly, center, radius):
    """The points of `poly` within `radius` of `center`, with their scalar fields."""
    keep = [i for i in range(poly.GetNumberOfPoints())
            if sum((a - b) ** 2 for a, b in zip(poly.GetPoint(i), center)) <= radius * radius]
    points = vtk.vtkPoints()
    cells = vtk.vtkCellArray()
    out = vtk.vtkPolyData()
    arrays = []
    for name in ("distance", "mean_curvature"):
        a = vtk.vtkDoubleArray()
        a.SetName(name)
        arrays.append((poly.GetPointData().GetArray(name), a))
    for r, i in enumerate(keep):
        points.InsertNextPoint(poly.GetPoint(i))
        cells.InsertNextCell(1)
        cells.InsertCellPoint(r)
        for src, dst in arrays:
            dst.InsertNextValue(src.GetValue(i))
    out.SetPoints(points)
    out.SetVerts(cells)
    for _, dst in arrays:
        out.GetPointData().AddArray(dst)
    return out


def values(poly, name):
    a = poly.GetPointData().GetArray(name)
    return [a.GetValue(i) for i in range(a.GetNumberOfTuples())]


def percentile(xs, q):
    s = sorted(xs)
    return s[min(len(s) - 1, max(0, int(q * (len(s) - 1))))]


def lookup_table(kind, lo, hi):
    ctf = vtk.vtkColorTransferFunction()
    if kind == "diverging":  # blue - white - red
        ctf.SetColorSpaceToDiverging()
        ctf.AddRGBPoint(lo, 0.23, 0.30, 0.75)
        ctf.AddRGBPoint(hi, 0.71, 0.02, 0.15)
    else:  # sequential: dark blue (on the surface) to yellow (far)
        ctf.AddRGBPoint(lo, 0.05, 0.03, 0.35)
        ctf.AddRGBPoint(lo + 0.5 * (hi - lo), 0.80, 0.25, 0.45)
        ctf.AddRGBPoint(hi, 0.99, 0.91, 0.15)
    lut = vtk.vtkLookupTable()
    lut.SetNumberOfTableValues(256)
    lut.SetRange(lo, hi)
    for i in range(256):
        c = ctf.GetColor(lo + (hi - lo) * i / 255.0)
        lut.SetTableValue(i, c[0], c[1], c[2], 1.0)
    lut.Build()
    return lut


def text(message, x, y, size, bold=False, justify_right=False):
    t = vtk.vtkTextActor()
    t.SetInput(message)
    p = t.GetTextProperty()
    p.SetFontSize(size)
    p.SetColor(0.1, 0.1, 0.1)
    p.SetBold(bold)
    if justify_right:
        p.SetJustificationToRight()
    t.SetDisplayPosition(x, y)
    return t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("dump_dir")
    ap.add_argument("out")
    ap.add_argument("title")
    ap.add_argument("--azimuth", type=float, default=30)
    ap.add_argument("--elevation", type=float, default=20)
    ap.add_argument("--zoom", type=float, default=1.0)
    ap.add_argument("--crop", default="")
    ap.add_argument("--size", type=int, default=360)
    ap.add_argument("--point-size", type=float, default=3.0)
    args = ap.parse_args()

    cols = pick_columns(read_runs(args.dump_dir))
    clouds = [read_cloud(args.dump_dir, run["index"]) for _, run in cols]
    if args.crop:
        x, y, z, radius = [float(v) for v in args.crop.split(",")]
        clouds = [crop(c, (x, y, z), radius) for c in clouds]
    # Color ranges from the clean sample (curvature) and the noisy input (distance).
    h = [abs(v) for v in values(clouds[0], "mean_curvature")]
    hmax = percentile(h, 0.95)
    dmax = percentile(values(clouds[1], "distance"), 0.95)
    rows = [("mean curvature", "mean_curvature", lookup_table("diverging", -hmax, hmax)),
            ("distance to the surface", "distance", lookup_table("sequential", 0.0, dmax))]

    size, label_h, bar_w, title_h = args.size, 44, 110, 40
    width = len(cols) * size + bar_w
    height = len(rows) * (size + label_h) + title_h
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    window.SetMultiSamples(0)

    background = vtk.vtkRenderer()
    background.SetViewport(0, 0, 1, 1)
    background.SetBackground(1, 1, 1)
    background.AddActor2D(text(args.title, 10, height - 30, 20, bold=True))
    window.AddRenderer(background)
    background.SetLayer(0)
    window.SetNumberOfLayers(2)

    bounds = clouds[0].GetBounds()
    center = [(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2]
    camera = vtk.vtkCamera()
    camera.SetFocalPoint(center)
    camera.SetPosition(center[0], center[1], center[2] + 4.0)
    camera.SetViewUp(0, 1, 0)
    camera.Azimuth(args.azimuth)
    camera.Elevation(args.elevation)
    camera.OrthogonalizeViewUp()
    camera.SetViewAngle(30)
    fit = vtk.vtkRenderer()  # moves the camera along its direction until the clean sample fits
    fit.SetActiveCamera(camera)
    fit.ResetCamera(bounds)
    camera.Zoom(args.zoom)

    for r, (row_label, field, lut) in enumerate(rows):
        y1 = 1.0 - (title_h + r * (size + label_h)) / height
        y0 = y1 - size / height
        for c, ((label, run), cloud) in enumerate(zip(cols, clouds)):
            ren = vtk.vtkRenderer()
            ren.SetLayer(1)
            ren.SetViewport(c * size / width, y0, (c + 1) * size / width, y1)
            ren.SetBackground(1, 1, 1)
            ren.SetActiveCamera(camera)
            cloud.GetPointData().SetActiveScalars(field)
            mapper = vtk.vtkPolyDataMapper()
            mapper.SetInputData(cloud)
            mapper.SetScalarModeToUsePointFieldData()
            mapper.SelectColorArray(field)
            mapper.SetLookupTable(lut)
            mapper.SetScalarRange(lut.GetRange())
            mapper.ScalarVisibilityOn()
            mapper.SetColorModeToMapScalars()
            actor = vtk.vtkActor()
            actor.SetMapper(mapper)
            actor.GetProperty().SetPointSize(args.point_size)
            actor.GetProperty().SetRenderPointsAsSpheres(True)
            ren.AddActor(actor)
            window.AddRenderer(ren)
            # Labels under each view: the column, and its point-to-mesh error.
            x = c * size + 8
            y = height - int(title_h + r * (size + label_h) + size) - 18
            caption = label
            if run["setting"] != "-" and r == 0:
                caption += "\n" + run["setting"].split(" (")[0]
            background.AddActor2D(text(caption, x, y - 8, 12))
            if r == 1:
                note = " (whole shape)" if args.crop else ""
                background.AddActor2D(text("p2m %.3f e-4%s" % (run["p2m"], note), x + size - 16, y + 2, 12,
                                           justify_right=True))
        bar = vtk.vtkScalarBarActor()
        bar.SetLookupTable(lut)
        bar.SetTitle(row_label.replace(" ", "\n", 1))
        bar.SetNumberOfLabels(3)
        bar.SetLabelFormat("%.3g")
        bar.GetTitleTextProperty().SetColor(0.1, 0.1, 0.1)
        bar.GetTitleTextProperty().SetFontSize(12)
        bar.GetLabelTextProperty().SetColor(0.1, 0.1, 0.1)
        bar.GetLabelTextProperty().SetFontSize(11)
        bar.SetUnconstrainedFontSize(True)
        bar.GetPositionCoordinate().SetCoordinateSystemToDisplay()
        bar.GetPositionCoordinate().SetValue(len(cols) * size + 10, height - int(title_h + r * (size + label_h) + size))
        bar.SetWidth(90.0 / width)
        bar.SetHeight(size / height)
        background.AddActor2D(bar)

    window.Render()
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(args.out)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


if __name__ == "__main__":
    main()
