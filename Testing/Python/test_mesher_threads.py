# SPDX-License-Identifier: GPL-3.0-or-later
"""Stage 4's faces on several threads (NumberOfThreads): seven bundled faces in one input,
in planes of their own, give the same mesh — every point, cell and array — on 1, 2 and 7
threads, and the same error when the node budget is past."""
import unittest

from vtkmodules.numpy_interface import dataset_adapter
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData

from agstest import ErrorLog, read, stages, transformed
from artgallerysubmap import vtkSubmapTFIMesher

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


def mesh(partition, threads, maximum_nodes=None):
    mesher = vtkSubmapTFIMesher()
    mesher.SetInputData(partition)
    mesher.SetNumberOfThreads(threads)
    if maximum_nodes:
        mesher.SetMaximumNodeCount(maximum_nodes)
    errors = ErrorLog(mesher)
    mesher.Update()
    return mesher.GetOutput(), errors.messages


def arrays(data):
    """Every array of the polydata, by where and name, with its points and cells."""
    wrapped = dataset_adapter.WrapDataObject(data)
    out = {"points": numpy.asarray(wrapped.Points), "polys": numpy.asarray(wrapped.Polygons)}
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
        cls.partition = stages(seven_faces(), ELEMENT_SIZE)[2]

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
