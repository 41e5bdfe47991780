# SPDX-License-Identifier: GPL-3.0-or-later
"""The faces on several threads (NumberOfThreads) in stages 1 to 4 and in Submap Mesh:
seven bundled faces in one input, in planes of their own, give the same diagram, partition
and mesh — every point, cell and array — on 1, 2 and 7 threads, and the same error (the
first face's) when the node budget is past or two faces' diagrams are broken; so do stages
2 and 3 on one large face, whose own steps take the threads."""
import random
import unittest

from vtkmodules.numpy_interface import dataset_adapter
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData

from vtkmodules.vtkCommonDataModel import VTK_POLY_LINE, vtkCellArray, vtkPolyData

from agstest import ErrorLog, read, stages, transformed
from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapMesh, vtkSubmapTFIMesher,
                              vtkVirtualFacePartitioner)

import numpy

FACES = ["plate_two_slots", "bracket_fillet", "l_fillet", "plate_circle_hole", "skyline_200", "arrow", "comb_6"]
ELEMENT_SIZE = 5.0


def seven_faces():
    """The faces, each moved to a place and plane of its own (turned about x by 10° more
    each), in one polydata."""
    append = vtkAppendPolyData()
    for k, name in enumerate(FACES):
        move = vtkTransform()
        move.Translate(0.0, 0.0, 500.0 * k)
        move.RotateX(10.0 * k)
        append.AddInputData(transformed(read(name), move))
    append.Update()
    return append.GetOutput()


def skyline(bars):
    """One face: `bars` bars 10 wide of random heights 10-90, no two neighbours alike, on a
    common base, as one closed polyline (the benchmarks' skylines, scaled)."""
    generator = random.Random(7)
    heights = [generator.randint(1, 9)]
    while len(heights) < bars:
        heights.append(generator.choice([h for h in range(1, 10) if h != heights[-1]]))
    outline = [(0.0, 0.0)]
    for k, height in enumerate(heights):
        outline += [(10.0 * k, 10.0 * height), (10.0 * (k + 1), 10.0 * height)]
    outline.append((10.0 * bars, 0.0))
    points = vtkPoints()
    line = vtkIdList()
    for x, y in outline:
        line.InsertNextId(points.InsertNextPoint(x, y, 0.0))
    line.InsertNextId(0)
    face = vtkPolyData()
    face.SetPoints(points)
    face.SetLines(vtkCellArray())
    face.InsertNextCell(VTK_POLY_LINE, line)
    return face


def mesh(partition, threads, maximum_nodes=None):
    mesher = vtkSubmapTFIMesher()
    mesher.SetInputData(partition)
    mesher.SetNumberOfThreads(threads)
    if maximum_nodes:
        mesher.SetMaximumNodeCount(maximum_nodes)
    errors = ErrorLog(mesher)
    mesher.Update()
    return mesher.GetOutput(), errors.messages


def run(algorithm, polydata, threads):
    """The algorithm's outputs on `polydata` with `threads` threads, and its errors."""
    algorithm.SetInputData(polydata)
    algorithm.SetNumberOfThreads(threads)
    errors = ErrorLog(algorithm)
    algorithm.Update()
    outputs = [algorithm.GetOutput(port) for port in range(algorithm.GetNumberOfOutputPorts())]
    return outputs, errors.messages


def with_dangling_lines(diagram, face_ids):
    """The diagram with a split line in each of the faces that runs from a reflex vertex of
    the face halfway to the next point of its loop but one, and ends there at a new point."""
    out = vtkPolyData()
    out.DeepCopy(diagram)
    kinds = out.GetPointData().GetArray("VertexKind")
    point_faces = out.GetPointData().GetArray("FaceId")
    for face_id in face_ids:
        reflex = next(i for i in range(out.GetNumberOfPoints())
                      if kinds.GetValue(i) == 2 and point_faces.GetValue(i) == face_id)
        a, b = out.GetPoint(reflex), out.GetPoint(reflex + 2)
        end = out.GetPoints().InsertNextPoint([(p + q) / 2.0 for p, q in zip(a, b)])
        for k in range(out.GetPointData().GetNumberOfArrays()):
            array = out.GetPointData().GetArray(k)
            array.InsertNextTuple1(face_id if array.GetName() == "FaceId" else 0)
        out.GetLines().InsertNextCell(2, (reflex, end))
        for k in range(out.GetCellData().GetNumberOfArrays()):
            array = out.GetCellData().GetArray(k)
            name = array.GetName()
            array.InsertNextTuple1(1 if name == "EdgeKind" else face_id if name == "FaceId" else 0)
    return out


def assert_same_arrays(test, outputs, expected, threads):
    for got, want in zip(outputs, expected):
        got, want = arrays(got), arrays(want)
        test.assertEqual(sorted(got), sorted(want), threads)
        for name in want:
            numpy.testing.assert_array_equal(got[name], want[name], "%s on %d threads" % (name, threads))


def arrays(data):
    """Every array of the polydata, by where and name, with its points and cells."""
    wrapped = dataset_adapter.WrapDataObject(data)
    out = {"points": numpy.asarray(wrapped.Points), "polys": numpy.asarray(wrapped.Polygons)}
    for kind, cells in (("verts", data.GetVerts()), ("lines", data.GetLines())):
        out[kind] = vtk_to_numpy(cells.GetConnectivityArray())
    for where, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData()),
                              ("field", data.GetFieldData())):
        for k in range(attributes.GetNumberOfArrays()):
            array = attributes.GetArray(k)
            out[where + " " + array.GetName()] = numpy.array(
                [array.GetTuple(t) for t in range(array.GetNumberOfTuples())])
    return out


class MesherThreads(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.faces = seven_faces()
        cls.marked, cls.diagram, cls.partition = stages(cls.faces, ELEMENT_SIZE)

    def test_each_stage_does_not_depend_on_the_threads(self):
        def marker():
            algorithm = vtkConcavityMarker()
            algorithm.SetElementSize(ELEMENT_SIZE)
            return algorithm
        for make, given in ((marker, self.faces), (vtkNotchDiagramBuilder, self.marked),
                            (vtkVirtualFacePartitioner, self.diagram)):
            expected, errors = run(make(), given, 1)
            self.assertEqual(errors, [])
            self.assertGreater(expected[0].GetNumberOfCells(), len(FACES))
            for threads in (2, 7):
                outputs, errors = run(make(), given, threads)
                self.assertEqual(errors, [], threads)
                assert_same_arrays(self, outputs, expected, threads)

    def test_the_loops_cell_arrays_do_not_depend_on_the_threads(self):
        # Stage 1 writes each face's loops on a thread, with the loop cell arrays it carries
        # on from the input's Frozen, TargetSize and FrozenCount.
        faces = vtkPolyData()
        faces.DeepCopy(self.faces)
        for name, value in (("Frozen", lambda c: c % 2), ("TargetSize", lambda c: 1.0 + c % 5),
                            ("FrozenCount", lambda c: c % 4)):
            array = vtkDoubleArray()
            array.SetName(name)
            for c in range(faces.GetNumberOfCells()):
                array.InsertNextValue(value(c))
            faces.GetCellData().AddArray(array)
        marker = vtkConcavityMarker()
        marker.SetElementSize(ELEMENT_SIZE)
        expected, errors = run(marker, faces, 1)
        self.assertEqual(errors, [])
        for name in ("Frozen", "TargetSize", "FrozenCount"):
            self.assertIsNotNone(expected[0].GetCellData().GetArray(name), name)
        for threads in (2, 7):
            outputs, errors = run(marker, faces, threads)
            self.assertEqual(errors, [], threads)
            assert_same_arrays(self, outputs, expected, threads)

    def test_one_large_face_does_not_depend_on_the_threads(self):
        # Within one face: stage 2's searches, pair search and part count (beside its
        # output), stage 3's walk (some 80,000 vertices: two threads).
        marker = vtkConcavityMarker()
        marker.SetElementSize(ELEMENT_SIZE)
        (marked,), errors = run(marker, skyline(35000), 1)
        self.assertEqual(errors, [])
        given = marked
        for make in (vtkNotchDiagramBuilder, vtkVirtualFacePartitioner):
            expected, errors = run(make(), given, 1)
            self.assertEqual(errors, [])
            outputs, errors = run(make(), given, 2)
            self.assertEqual(errors, [])
            assert_same_arrays(self, outputs, expected, 2)
            given = expected[0]
        self.assertGreater(given.GetNumberOfPoints(), 80000)

    def test_submap_mesh_does_not_depend_on_the_threads(self):
        def submap():
            algorithm = vtkSubmapMesh()
            algorithm.SetElementSize(ELEMENT_SIZE)
            return algorithm
        expected, errors = run(submap(), self.faces, 1)
        self.assertEqual(errors, [])
        self.assertEqual(len(expected), 2)
        for threads in (2, 7):
            outputs, errors = run(submap(), self.faces, threads)
            self.assertEqual(errors, [], threads)
            assert_same_arrays(self, outputs, expected, threads)

    def test_a_partition_error_is_the_first_face_s_on_any_threads(self):
        broken = with_dangling_lines(self.diagram, (1, 4))
        messages = [run(vtkVirtualFacePartitioner(), broken, threads)[1] for threads in (1, 2, 7)]
        self.assertEqual(len(messages[0]), 1, messages[0])
        self.assertIn("input cell %d" % self.diagram.GetNumberOfCells(), messages[0][0])
        # Face 1's error, not face 4's (their points differ).
        only_first = run(vtkVirtualFacePartitioner(), with_dangling_lines(self.diagram, (1,)), 1)[1]
        only_second = run(vtkVirtualFacePartitioner(), with_dangling_lines(self.diagram, (4,)), 1)[1]
        self.assertEqual(messages[0], only_first)
        self.assertNotEqual(only_first, only_second)
        self.assertEqual(messages[1], messages[0])
        self.assertEqual(messages[2], messages[0])

    def test_the_mesh_does_not_depend_on_the_threads(self):
        one, errors = mesh(self.partition, 1)
        self.assertEqual(errors, [])
        self.assertEqual(one.GetCellData().GetArray("FaceId").GetRange(), (0.0, len(FACES) - 1.0))
        expected = arrays(one)
        for threads in (2, 7):
            output, errors = mesh(self.partition, threads)
            self.assertEqual(errors, [], threads)
            got = arrays(output)
            self.assertEqual(sorted(got), sorted(expected), threads)
            for name in expected:
                numpy.testing.assert_array_equal(got[name], expected[name], "%s on %d threads" % (name, threads))

    def test_an_error_does_not_depend_on_the_threads(self):
        messages = [mesh(self.partition, threads, maximum_nodes=200)[1] for threads in (1, 2, 7)]
        self.assertEqual(len(messages[0]), 1)
        self.assertIn("MaximumNodeCount", messages[0][0])
        self.assertEqual(messages[1], messages[0])
        self.assertEqual(messages[2], messages[0])


if __name__ == "__main__":
    unittest.main()
