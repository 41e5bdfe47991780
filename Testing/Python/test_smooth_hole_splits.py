# SPDX-License-Identifier: GPL-3.0-or-later
"""Smooth holes whose polygon has a vertex on each of the face's principal axes, where the
rays that split a smooth hole (SmoothHoleSplits) pass through a node: stages 1 to 3 succeed,
the partitioner's exact partition check passes, every hole gets its four split points and no
split point lies within rounding of a node.

The case that failed: a 40 x 40 plate with a 24-gon hole (r = 5, centre (20.1, 20.3)), its
first vertex on the principal axis, turned 0.3 rad in its plane. At ElementSize 1 stage 2
found no admissible split line from a split point inserted on top of a node; at 0.5 it
inserted a point 4e-15 from a node and stage 3 refused the loop's duplicate consecutive
points. The family: hole polygons of 8 to 64 sides, turned by 0.01 to 1.5 rad, one hole,
two holes a fraction of an element size apart, and a hole that close to the outer loop, at
several element sizes (FeatureAngle 50, so that even the octagon is a smooth hole).

Run with pvpython, the build's python folder on PYTHONPATH."""
import itertools
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner

VIRTUAL_REFLEX = 3  # VertexKind
SIDES = (8, 12, 16, 24, 32, 48, 64)
TURNS = (0.01, 0.1, 0.3, 0.7854, 1.0, 1.5)
ELEMENT_SIZES = (2.0, 1.0, 0.5, 0.25)
RADIUS = 5.0
# Holes (centres) in the 40 x 40 plate: the reported one; two 0.3 apart; one 0.3 from the
# outer loop.
LAYOUTS = {
    "one hole": [(20.1, 20.3)],
    "holes near each other": [(14.85, 20.3), (25.15, 20.3)],
    "hole near the outer loop": [(5.3, 20.3)],
}


def turned_plate(centres, sides, turn):
    """The plate with a `sides`-gon hole of RADIUS at each centre, its first vertex at angle
    0 (on the plate's axis), all turned by `turn` radians about the origin, in double
    precision (float coordinates would move the vertices off the axes)."""
    c, s = math.cos(turn), math.sin(turn)
    points, cells = vtkPoints(), vtkCellArray()
    points.SetDataTypeToDouble()

    def add_loop(corners):
        ids = [points.InsertNextPoint(c * x - s * y, s * x + c * y, 0.0) for x, y in corners]
        cells.InsertNextCell(len(ids) + 1, ids + ids[:1])

    add_loop([(0, 0), (40, 0), (40, 40), (0, 40)])
    for cx, cy in centres:
        add_loop([(cx + RADIUS * math.cos(2 * math.pi * k / sides), cy + RADIUS * math.sin(2 * math.pi * k / sides))
                  for k in range(sides)])
    plate = vtkPolyData()
    plate.SetPoints(points)
    plate.SetLines(cells)
    return plate


class SmoothHoleSplits(unittest.TestCase):
    def setUp(self):
        self.marker = vtkConcavityMarker()
        # An octagon's vertices turn by 45 degrees: corners at the default FeatureAngle (30),
        # a smooth hole below this.
        self.marker.SetFeatureAngle(50.0)
        self.diagram = vtkNotchDiagramBuilder()
        self.diagram.SetInputConnection(self.marker.GetOutputPort())
        self.partition = vtkVirtualFacePartitioner()
        self.partition.SetInputConnection(self.diagram.GetOutputPort())
        self.errors = ErrorLog(self.marker, self.diagram, self.partition)

    def run_stages(self, centres, sides, turn, element_size):
        self.errors.messages.clear()
        self.marker.SetInputData(turned_plate(centres, sides, turn))
        self.marker.SetElementSize(element_size)
        self.partition.Update()
        return self.diagram.GetOutput(), self.partition.GetOutput()

    def check(self, layout, sides, turn, element_size):
        case = "%s, %d-gon, turned %g rad, ElementSize %g" % (layout, sides, turn, element_size)
        centres = LAYOUTS[layout]
        diagram, partition = self.run_stages(centres, sides, turn, element_size)
        self.assertEqual(self.errors.messages, [], case)
        self.assertGreaterEqual(partition.GetNumberOfPolys(), 4, case)
        # Four split points per hole, none within rounding of the loop points beside it.
        kinds = diagram.GetPointData().GetArray("VertexKind")
        loop_ids = diagram.GetPointData().GetArray("LoopId")
        splits = 0
        spacing = 0.7 * element_size  # the default DetectionSizeFactor
        lines = diagram.GetLines()
        lines.InitTraversal()
        ids = vtkIdList()
        while lines.GetNextCell(ids):
            loop = [ids.GetId(k) for k in range(ids.GetNumberOfIds() - 1)]
            if ids.GetId(0) != ids.GetId(ids.GetNumberOfIds() - 1) or loop_ids.GetValue(loop[0]) < 1:
                continue  # not a hole loop
            for k, point in enumerate(loop):
                if kinds.GetValue(point) != VIRTUAL_REFLEX:
                    continue
                splits += 1
                for neighbour in (loop[k - 1], loop[(k + 1) % len(loop)]):
                    gap = math.dist(diagram.GetPoint(point), diagram.GetPoint(neighbour))
                    self.assertGreater(gap, 1e-3 * spacing, "%s: split point %d" % (case, point))
        self.assertEqual(splits, 4 * len(centres), case)

    def test_the_reported_plate(self):
        for element_size in (1.0, 0.5):
            self.check("one hole", 24, 0.3, element_size)

    def test_holes_with_a_vertex_on_each_principal_axis(self):
        for layout, sides, turn, element_size in itertools.product(LAYOUTS, SIDES, TURNS, ELEMENT_SIZES):
            self.check(layout, sides, turn, element_size)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
