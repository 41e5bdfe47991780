# SPDX-License-Identifier: GPL-3.0-or-later
"""Random rectilinear faces for tests: a random cluster of unit grid cells, without pinches
(cells that touch only at a corner), as closed polylines; optionally with square holes of
one cell, away from each other and from the outer boundary. Deterministic per seed."""
import bisect
import random

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def _grow(rng, size, cells):
    # The cells kept sorted as they come (sorting them anew at every step was most of the time).
    filled = [(size // 2, size // 2)]
    while len(filled) < cells:
        x, y = rng.choice(filled)
        dx, dy = rng.choice(((1, 0), (-1, 0), (0, 1), (0, -1)))
        cell = (x + dx, y + dy)
        if 0 <= cell[0] < size and 0 <= cell[1] < size:
            at = bisect.bisect_left(filled, cell)
            if at == len(filled) or filled[at] != cell:
                filled.insert(at, cell)
    return set(filled)


def _fill_enclosed(size, filled):
    """Empty cells the border cannot reach become filled: the face has no hole yet."""
    outside, stack = set(), [(-1, -1)]
    while stack:
        x, y = stack.pop()
        if (x, y) in outside or (x, y) in filled or not (-1 <= x <= size and -1 <= y <= size):
            continue
        outside.add((x, y))
        stack.extend(((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)))
    return {(x, y) for x in range(size) for y in range(size) if (x, y) not in outside}


def _remove_pinches(filled):
    """Fill one empty cell of every 2 x 2 block whose filled cells touch only diagonally."""
    changed = True
    while changed:
        changed = False
        for x, y in sorted(filled):
            for dx, dy in ((1, 1), (1, -1)):
                if (x + dx, y + dy) in filled and (x + dx, y) not in filled and (x, y + dy) not in filled:
                    filled.add((x + dx, y))
                    changed = True
    return filled


def cell_loops(filled):
    """Boundary loops, the face on the left: outer loops counter-clockwise, holes clockwise;
    the loop through the lowest corner (an outer one) first."""
    edges = {}
    for x, y in filled:
        for (dx, dy), (a, b) in (((0, -1), ((x, y), (x + 1, y))), ((1, 0), ((x + 1, y), (x + 1, y + 1))),
                                 ((0, 1), ((x + 1, y + 1), (x, y + 1))), ((-1, 0), ((x, y + 1), (x, y)))):
            if (x + dx, y + dy) not in filled:
                edges[a] = b
    loops = []
    while edges:
        start, _ = min(edges.items())
        loop, point = [], start
        while True:
            loop.append(point)
            point = edges.pop(point)
            if point == start:
                break
        # Drop the points where the loop runs straight on.
        corners = [p for i, p in enumerate(loop)
                   if (loop[i - 1][0] - p[0]) * (loop[(i + 1) % len(loop)][1] - p[1]) !=
                   (loop[i - 1][1] - p[1]) * (loop[(i + 1) % len(loop)][0] - p[0])]
        loops.append(corners)
    return loops


def random_cells(rng, size=9, cells=30, holes=0):
    """The filled unit cells (x, y) of a random cluster grown in a size x size grid, with up to
    `holes` cells emptied, each with two filled rings of cells around it."""
    filled = _remove_pinches(_fill_enclosed(size, _grow(rng, size, cells)))
    for _ in range(holes):
        inner = [(x, y) for x, y in sorted(filled)
                 if all((x + i, y + j) in filled for i in (-2, -1, 0, 1, 2) for j in (-2, -1, 0, 1, 2))]
        if inner:
            filled.discard(rng.choice(inner))
    return filled


def random_face(seed, size=9, cells=30, holes=0):
    """A vtkPolyData with the face's loops, and the loops as lists of (x, y)."""
    loops = cell_loops(random_cells(random.Random(seed), size, cells, holes))
    return loops_polydata(loops), loops


def loops_polydata(loops):
    """A vtkPolyData with one closed polyline per loop (lists of (x, y))."""
    points, cells = vtkPoints(), vtkCellArray()
    points.SetDataTypeToDouble()
    for loop in loops:
        ids = [points.InsertNextPoint(x, y, 0.0) for x, y in loop]
        cells.InsertNextCell(len(ids) + 1, ids + ids[:1])
    face = vtkPolyData()
    face.SetPoints(points)
    face.SetLines(cells)
    return face
