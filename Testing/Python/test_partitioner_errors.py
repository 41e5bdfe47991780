# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input to vtkVirtualFacePartitioner: each case gives exactly one clear error and an
empty output, and the filter then works again on good input. And PrintSelf prints every
parameter.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import math
import sys
import unittest

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform

from agstest import ErrorLog, read, stages, transformed
from artgallerysubmap import vtkVirtualFacePartitioner
from test_notch_diagram import closed_polyline


def diagram_of(name, element_size):
    """A copy of the face's notch diagram, to feed the partitioner by hand."""
    out = vtkPolyData()
    out.DeepCopy(stages(read(name), element_size)[1])
    return out


def with_extra_line(diagram, start, end_point):
    """The diagram with one more split line, from point `start` to a new point."""
    out = vtkPolyData()
    out.DeepCopy(diagram)
    end = out.GetPoints().InsertNextPoint(end_point)
    for a in range(out.GetPointData().GetNumberOfArrays()):
        out.GetPointData().GetArray(a).InsertNextTuple1(0)
    return with_extra_link(out, start, end)


def with_extra_link(diagram, start, end):
    """The diagram with one more split line, between two of its points."""
    out = vtkPolyData()
    out.DeepCopy(diagram)
    out.GetLines().InsertNextCell(2, (start, end))
    for a in range(out.GetCellData().GetNumberOfArrays()):
        array = out.GetCellData().GetArray(a)
        array.InsertNextTuple1(1 if array.GetName() == "EdgeKind" else 0)
    return out


class BadInput(unittest.TestCase):
    def run_case(self, polydata, *words):
        partition = vtkVirtualFacePartitioner()
        errors = ErrorLog(partition)
        partition.SetInputData(polydata)
        partition.Update()
        self.assertEqual(len(errors.messages), 1, errors.messages)
        for word in words:
            self.assertIn(word, errors.messages[0])
        self.assertEqual(partition.GetOutput().GetNumberOfCells(), 0)
        errors.messages.clear()
        partition.SetInputData(diagram_of("l_shape", 5.0))
        partition.Update()
        self.assertEqual(errors.messages, [])
        self.assertEqual(partition.GetOutput().GetNumberOfPolys(), 2)

    def test_empty_input(self):
        self.run_case(vtkPolyData(), "empty")

    def test_arbitrary_polydata(self):
        self.run_case(closed_polyline([(0, 0), (10, 0), (10, 10), (0, 10)]), "EdgeKind",
                      "Notch Diagram Builder")

    def test_dangling_link(self):
        diagram = diagram_of("l_shape", 5.0)
        # From the reflex corner (20, 20) to a point inside the face that nothing meets.
        kinds = diagram.GetPointData().GetArray("VertexKind")
        reflex = next(i for i in range(diagram.GetNumberOfPoints()) if kinds.GetValue(i) == 2)
        self.run_case(with_extra_line(diagram, reflex, (40.0, 10.0, 0.0)), "dangles", "input cell")

    def test_link_to_a_point_that_does_not_exist(self):
        diagram = diagram_of("l_shape", 5.0)
        link = with_extra_link(diagram, 0, diagram.GetNumberOfPoints() + 5)
        self.run_case(link, "input cell", "refers to point")

    def point_near(self, diagram, x, y):
        return min(range(diagram.GetNumberOfPoints()),
                   key=lambda i: math.dist(diagram.GetPoint(i)[:2], (x, y)))

    def test_link_crossing_the_boundary(self):
        # From the bottom edge at (40, 0) to the top of the L's arm at (10, 50): it crosses
        # the arm's side x = 20 at y = 33.3 and runs outside the face there.
        diagram = diagram_of("l_shape", 5.0)
        link = with_extra_link(diagram, self.point_near(diagram, 40, 0), self.point_near(diagram, 10, 50))
        self.run_case(link, "input cell", "leaves the face", "crosses or touches the boundary")

    def test_link_outside_the_face(self):
        # From the corner (60, 20) to the corner (20, 50): across the L's missing square,
        # touching the boundary only at its ends.
        diagram = diagram_of("l_shape", 5.0)
        link = with_extra_link(diagram, self.point_near(diagram, 60, 20), self.point_near(diagram, 20, 50))
        self.run_case(link, "input cell", "leaves the face", "(60, 20, 0)")

    def test_places_are_named_in_the_inputs_own_coordinates(self):
        # The same link on the L turned a quarter about the x axis and raised by 7: the face's
        # plane is y = 7, its corner (60, 20) is at (60, 7, 20) (the plane's own coordinates
        # would be other numbers).
        turn = vtkTransform()
        turn.Translate(0, 7, 0)
        turn.RotateX(90)
        diagram = stages(transformed(read("l_shape"), turn), 5.0)[1]
        corner = min(range(diagram.GetNumberOfPoints()), key=lambda i: math.dist(diagram.GetPoint(i), (60, 7, 20)))
        other = min(range(diagram.GetNumberOfPoints()), key=lambda i: math.dist(diagram.GetPoint(i), (20, 7, 50)))
        self.run_case(with_extra_link(diagram, corner, other), "leaves the face", "(60, 7, 20)")

    def test_link_along_the_boundary(self):
        # From the corner (0, 0) along the bottom edge to (40, 0).
        diagram = diagram_of("l_shape", 5.0)
        link = with_extra_link(diagram, self.point_near(diagram, 0, 0), self.point_near(diagram, 40, 0))
        self.run_case(link, "input cell", "leaves the face", "along its edge")

    def test_print_self_prints_every_parameter(self):
        partition = vtkVirtualFacePartitioner()
        partition.ShowVirtualEdgesOn()
        partition.VerifyEveryPairOn()
        printed = str(partition)
        for line in ("ShowVirtualEdges: On", "VerifyPartition: On", "VerifyEveryPair: On"):
            self.assertIn(line, printed)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
