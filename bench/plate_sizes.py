# SPDX-License-Identifier: GPL-3.0-or-later
"""Whether Submap Mesh keeps the element size on plates with holes: a 200 x 200 plate with
blocks of round holes (2 x 2 to 4 x 4, pitch 8 to 20, radius 1 or 2), bolt circles (4 to
12 holes of radius 3 around one of radius 8), a row of holes near an edge, a block of
square holes and a mix, at ElementSize 1 and 2, with SmoothHoleSplits 0 (bridges) and 4.
Prints a Markdown table: the quads against area / ElementSize^2 for the whole mesh and for
its worst virtual face (of those that should hold 20 quads or more), and a count of the
meshes where a virtual face gets under a quarter of its share.

Run: PYTHONPATH=<build>/python pvpython bench/plate_sizes.py"""
import math

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from artgallerysubmap import vtkSubmapMesh

SIDE = 200.0


def plate(holes):
    """The plate [0, SIDE]^2 with the holes (clockwise point lists) as one polydata."""
    points = vtkPoints()
    cells = vtkCellArray()
    for loop in [[(0.0, 0.0), (SIDE, 0.0), (SIDE, SIDE), (0.0, SIDE)]] + holes:
        ids = [points.InsertNextPoint(x, y, 0.0) for x, y in loop]
        cells.InsertNextCell(len(ids) + 1, ids + ids[:1])
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.SetLines(cells)
    return polydata


def circle(cx, cy, r, sides=24):
    return [(cx + r * math.cos(-2 * math.pi * k / sides), cy + r * math.sin(-2 * math.pi * k / sides))
            for k in range(sides)]


def square(cx, cy, side):
    h = side / 2
    return [(cx - h, cy - h), (cx - h, cy + h), (cx + h, cy + h), (cx + h, cy - h)]


def cases():
    for n in (2, 3, 4):
        for pitch in (8.0, 10.0, 20.0):
            for r in (1.0, 2.0):
                first = SIDE / 2 - pitch * (n - 1) / 2
                yield ("block %dx%d, pitch %g, r %g" % (n, n, pitch, r),
                       [circle(first + pitch * i, first + pitch * j, r) for i in range(n) for j in range(n)])
    for k in (4, 6, 8, 12):
        for radius in (20.0, 40.0):
            angles = [2 * math.pi * i / k for i in range(k)]
            yield ("bolt circle of %d, R %g" % (k, radius),
                   [circle(100 + radius * math.cos(a), 100 + radius * math.sin(a), 3.0) for a in angles]
                   + [circle(100, 100, 8.0)])
    yield "row near an edge", [circle(10 + 15 * i, 8.0, 2.0) for i in range(12)]
    yield "block of square holes", [square(90 + 10 * i, 90 + 10 * j, 4.0) for i in range(3) for j in range(3)]
    yield "mixed", [square(60, 60, 6), circle(75, 60, 3), square(90, 60, 6), circle(140, 140, 5)]


def quad_area(cell):
    p = [cell.GetPoints().GetPoint(j) for j in range(cell.GetNumberOfPoints())]
    return 0.5 * abs(sum(p[j][0] * p[(j + 1) % len(p)][1] - p[(j + 1) % len(p)][0] * p[j][1] for j in range(len(p))))


def shares(holes, element_size, splits):
    """Quads over area / h^2: the whole mesh's, and the worst virtual face's with its id."""
    mesh = vtkSubmapMesh()
    mesh.SetInputData(plate(holes))
    mesh.SetElementSize(element_size)
    mesh.SetSmoothHoleSplits(splits)
    mesh.SetGlobalWarningDisplay(False)
    mesh.Update()
    out = mesh.GetOutput()
    if out.GetNumberOfCells() == 0:
        return None
    faces = vtk_to_numpy(out.GetCellData().GetArray("VirtualFaceId"))
    areas = {}
    for c in range(out.GetNumberOfCells()):
        areas.setdefault(int(faces[c]), []).append(quad_area(out.GetCell(c)))
    h2 = element_size ** 2
    whole = out.GetNumberOfCells() / (sum(sum(a) for a in areas.values()) / h2)
    worst = min((len(a) / (sum(a) / h2), f) for f, a in areas.items() if sum(a) / h2 >= 20)
    return whole, worst


def main():
    print("| plate | ElementSize | SmoothHoleSplits | quads / (area / h²) | worst virtual face | its share |")
    print("|---|---:|---:|---:|---:|---:|")
    under, total = 0, 0
    for name, holes in cases():
        for element_size in (1.0, 2.0):
            for splits in (0, 4):
                total += 1
                result = shares(holes, element_size, splits)
                if result is None:
                    print("| %s | %g | %d | error | - | - |" % (name, element_size, splits))
                    continue
                whole, (worst, face) = result
                under += 1 if worst < 0.25 else 0
                print("| %s | %g | %d | %.2f | %d | %.3f |" % (name, element_size, splits, whole, face, worst))
    print()
    print("Meshes with a virtual face under a quarter of its share: %d of %d" % (under, total))


if __name__ == "__main__":
    main()
