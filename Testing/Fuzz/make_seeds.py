# SPDX-License-Identifier: GPL-3.0-or-later
"""Writes the fuzz target's seed corpus from the bundled faces (Data/*.vtp, at faces.json's
element sizes) in FuzzCore.cxx's byte format: each face's first three loops on a 256 x 256
grid (at most 64 points a loop, evenly sampled), once without and once with chords.

Usage: pvpython make_seeds.py DATA_DIR SEED_DIR"""
import json
import os
import sys

from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

GRID = 255
MOST_POINTS = 64
MOST_LOOPS = 3


def loops_of(polydata):
    """The point lists of the closed polylines and polygons, the closing point dropped."""
    loops = []
    for cells in (polydata.GetLines(), polydata.GetPolys()):
        ids = vtkIdList()
        cells.InitTraversal()
        while cells.GetNextCell(ids):
            points = [polydata.GetPoint(ids.GetId(k))[:2] for k in range(ids.GetNumberOfIds())]
            if len(points) > 3 and points[0] == points[-1]:
                loops.append(points[:-1])
            elif cells is polydata.GetPolys():
                loops.append(points)
    return loops


def encoded(loops, element_size, chords):
    xs = [x for loop in loops for x, _ in loop]
    ys = [y for loop in loops for _, y in loop]
    scale = GRID / max(max(xs) - min(xs), max(ys) - min(ys))
    size_code = min(63, max(0, round((element_size * scale - 1.0) / 0.25)))
    data = [size_code, 0, len(loops) - 1]
    for loop in loops:
        step = max(1, -(-len(loop) // MOST_POINTS))
        grid = []
        for x, y in loop[::step]:
            point = (round((x - min(xs)) * scale), round((y - min(ys)) * scale))
            if not grid or grid[-1] != point:
                grid.append(point)
        data.append(len(grid) - 3)
        for point in grid:
            data.extend(point)
    for i, j in chords:
        data.extend((i, j))
    return bytes(data)


def main(data_dir, seed_dir):
    os.makedirs(seed_dir, exist_ok=True)
    for face in json.load(open(os.path.join(data_dir, "faces.json"))):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(data_dir, face["name"] + ".vtp"))
        reader.Update()
        loops = loops_of(reader.GetOutput())[:MOST_LOOPS]
        if not loops:
            continue  # faces given as open polylines
        n = min(len(loops[0]), MOST_POINTS)
        for suffix, chords in (("", []), ("_chords", [(0, n // 2), (n // 4, 3 * n // 4)])):
            with open(os.path.join(seed_dir, face["name"] + suffix), "wb") as seed:
                seed.write(encoded(loops, face["element_size"], chords))


if __name__ == "__main__":
    main(*sys.argv[1:3])
