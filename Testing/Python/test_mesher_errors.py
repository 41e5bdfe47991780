# SPDX-License-Identifier: GPL-3.0-or-later
"""Bad input to vtkSubmapTFIMesher, fed by hand: each case gives exactly one clear error and
an empty output, and the filter then meshes good input again. Also its parameters' ranges
and PrintSelf, and good input that gave errors: maps whose counts cannot agree.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdTypeArray, vtkPoints, vtkUnsignedCharArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog, read, stages
from artgallerysubmap import vtkSubmapTFIMesher


def partition(points, polygons, kinds=None, element_size=1.0, arrays=("VirtualFaceId", "FaceId", "VertexKind")):
    """A stage-3 output built by hand: the polygons over the points, every point a corner
    unless `kinds` says otherwise."""
    data = vtkPolyData()
    coordinates = vtkPoints()
    coordinates.SetDataTypeToDouble()
    for x, y in points:
        coordinates.InsertNextPoint(x, y, 0.0)
    cells = vtkCellArray()
    for polygon in polygons:
        cells.InsertNextCell(len(polygon), polygon)
    data.SetPoints(coordinates)
    data.SetPolys(cells)
    for name in ("VirtualFaceId", "FaceId"):
        if name in arrays:
            ids = vtkIdTypeArray()
            ids.SetName(name)
            for p in range(len(polygons)):
                ids.InsertNextValue(p if name == "VirtualFaceId" else 0)
            data.GetCellData().AddArray(ids)
    if "VertexKind" in arrays:
        kind = vtkUnsignedCharArray()
        kind.SetName("VertexKind")
        for p in range(len(points)):
            kind.InsertNextValue(1 if kinds is None else kinds[p])
        data.GetPointData().AddArray(kind)
    size = vtkDoubleArray()
    size.SetName("ElementSize")
    size.InsertNextValue(element_size)
    data.GetFieldData().AddArray(size)
    return data


SQUARES = [(0, 0), (10, 0), (10, 10), (0, 10), (20, 0), (20, 10)]


class BadInput(unittest.TestCase):
    def run_case(self, polydata, *words, element_size=-1.0):
        mesher = vtkSubmapTFIMesher()
        mesher.SetElementSize(element_size)
        errors = ErrorLog(mesher)
        mesher.SetInputData(stages(read("l_shape"), 5.0)[2])
        mesher.Update()
        self.assertEqual(errors.messages, [])
        self.assertGreater(mesher.GetOutput().GetNumberOfCells(), 0)
        mesher.SetInputData(polydata)
        mesher.Update()
        self.assertEqual(len(errors.messages), 1, errors.messages)
        for word in words:
            self.assertIn(word, errors.messages[0])
        self.assertEqual(mesher.GetOutput().GetNumberOfCells(), 0)
        self.assertEqual(mesher.GetOutput().GetNumberOfPoints(), 0)
        errors.messages.clear()
        mesher.SetInputData(partition(SQUARES, [(0, 1, 2, 3), (1, 4, 5, 2)]))
        mesher.Update()
        self.assertEqual(errors.messages, [])
        self.assertEqual(mesher.GetOutput().GetNumberOfPolys(), 200)

    def test_empty_input(self):
        self.run_case(vtkPolyData(), "empty")

    def test_no_polygons(self):
        self.run_case(stages(read("l_shape"), 5.0)[1], "VirtualFaceId", "Virtual Face Partitioner")

    def test_missing_arrays(self):
        for missing in ("VirtualFaceId", "FaceId", "VertexKind"):
            arrays = [a for a in ("VirtualFaceId", "FaceId", "VertexKind") if a != missing]
            self.run_case(partition(SQUARES, [(0, 1, 2, 3)], arrays=arrays), missing)

    def test_no_element_size(self):
        self.run_case(partition(SQUARES, [(0, 1, 2, 3)], element_size=0.0), "element size")

    def test_point_that_does_not_exist(self):
        self.run_case(partition(SQUARES, [(0, 1, 2, 9)]), "refers to point")

    def test_hanging_node(self):
        # The right square has a point in the middle of the edge it shares, the left does not.
        points = SQUARES + [(10, 5)]
        self.run_case(partition(points, [(0, 1, 2, 3), (1, 4, 5, 2, 6)]), "do not conform")

    def test_overlapping_faces(self):
        points = SQUARES + [(5, 0), (15, 0), (15, 10), (5, 10)]
        self.run_case(partition(points, [(0, 1, 2, 3), (6, 7, 8, 9)]), "do not partition", "outer")

    def test_self_intersecting_face(self):
        self.run_case(partition(SQUARES, [(0, 1, 3, 2)]), "virtual face 0", "not a simple polygon")

    def test_face_turned_over(self):
        # The right square runs clockwise: it walks the shared edge the same way as the left.
        self.run_case(partition(SQUARES, [(0, 1, 2, 3), (1, 2, 5, 4)]), "do not partition")

    def test_bridge_walked_both_ways(self):
        # A square with a square hole, joined by a bridge from (0, 0) to (4, 4): one part
        # walks the bridge both ways.
        points = [(0, 0), (10, 0), (10, 10), (0, 10), (4, 4), (4, 6), (6, 6), (6, 4)]
        self.run_case(partition(points, [(0, 1, 2, 3, 0, 4, 5, 6, 7, 4)]), "both ways", "SmoothHoleSplits")


class CountsThatCannotAgree(unittest.TestCase):
    def test_maps_whose_sides_cannot_agree_become_primitives(self):
        # Filleted faces of the property test (bug 2 of docs/ROBUSTNESS.md; the second the
        # 10^5 run's arcs:0:1:5400) where virtual faces split at their bends made maps that no
        # integer counts made agree ("no integer counts within the bounds ..."): those maps
        # become polygon primitives, and the faces mesh, none inverted. (The first's error
        # named points the bend splits added, and the message read past the input's point
        # ids for them: the GoogleTest
        # MeshSubmap.FrozenCountsThatCannotAgreeNameThePointsTheSplitsAddedByTheirPlace
        # keeps that case, with frozen counts, which stay an error.)
        for name in ("Regression/arcs_no_integer_counts", "Regression/arcs_maps_without_counts"):
            with self.subTest(face=name):
                mesher = vtkSubmapTFIMesher()
                errors = ErrorLog(mesher)
                mesher.SetInputData(stages(read(name), 0.5)[2])
                mesher.Update()
                self.assertEqual(errors.messages, [])
                fields = mesher.GetOutput().GetFieldData()
                self.assertGreater(fields.GetArray("PrimitiveFaceCount").GetValue(0), 0)
                self.assertEqual(fields.GetArray("InvertedQuadCount").GetValue(0), 0)


class BoundaryVerticesMovedOntoTheInput(unittest.TestCase):
    def assert_meshes_cleanly(self, name):
        """The face `name` meshes at ElementSize 0.5 without an error or an inverted quad."""
        mesher = vtkSubmapTFIMesher()
        errors = ErrorLog(mesher)
        mesher.SetInputData(stages(read(name), 0.5)[2])
        mesher.Update()
        self.assertEqual(errors.messages, [])
        self.assertGreater(mesher.GetOutput().GetNumberOfCells(), 0)
        self.assertEqual(mesher.GetOutput().GetFieldData().GetArray("InvertedQuadCount").GetValue(0), 0)

    def test_a_crossing_beside_a_moved_vertex_moves_with_it(self):
        # The property test's star:1:1:24831 (bug 2 of docs/ROBUSTNESS.md): a pair line
        # passed a hole's virtual reflex vertex by 0.016, crossing that vertex's own line
        # there. Stage 4 moved the vertex 0.018 onto the hole's arc, past the crossing, and
        # the virtual face between them was no longer a simple polygon. The crossing moves
        # with it now, and the face meshes.
        self.assert_meshes_cleanly("Regression/star_crossing_beside_a_moved_vertex")

    def test_a_split_line_beside_a_moved_vertex_bends_with_it(self):
        # The property test's star:1:1:71903: a pair line from a hole's virtual reflex
        # vertex passed another hole's by 0.010, along the chords of its arc. Stage 4 moved
        # that vertex 0.021 onto the arc, across the line, and the sliver between the line
        # and the vertex's own line was no simple polygon. The line bends with the vertex now
        # (ags::BendSharedSegmentsBesideMovedPoints), and the face meshes.
        self.assert_meshes_cleanly("Regression/star_line_beside_a_moved_vertex")


class Parameters(unittest.TestCase):
    def test_ranges_are_clamped(self):
        mesher = vtkSubmapTFIMesher()
        mesher.SetSmoothingThreshold(2.0)
        self.assertEqual(mesher.GetSmoothingThreshold(), 1.0)
        mesher.SetSmoothingIterations(-3)
        self.assertEqual(mesher.GetSmoothingIterations(), 0)

    def test_print_self_prints_every_parameter(self):
        text = str(vtkSubmapTFIMesher())
        for name in ("ElementSize", "SmoothingThreshold", "SmoothingIterations", "ComputeQuality"):
            self.assertIn(name + ":", text)


if __name__ == "__main__":
    unittest.main()
