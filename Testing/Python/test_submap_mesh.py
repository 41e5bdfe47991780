# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkSubmapMesh, the one-step filter: its mesh and partition equal the four stages chained
by hand (same points, cells and arrays) on bundled faces, with and without holes and with
other parameters than the defaults; an error in a stage is one error, from the one-step
filter, naming the stage, with empty outputs; progress runs from 0 to 1; an abort leaves
empty outputs and no error; the parameters are clamped and printed.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import os
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPolyData

from agstest import DATA, FACES, ErrorLog, read
from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapMesh,
                              vtkSubmapTFIMesher, vtkVirtualFacePartitioner)

ELEMENT_SIZE = {face["name"]: face["element_size"] for face in FACES}
# Two with holes (one smooth, one of slots), a fillet, a virtual reflex vertex, many notches.
EQUALITY_FACES = ("plate_two_slots", "plate_circle_hole", "bracket_fillet", "l_fillet", "comb_6",
                  "skyline_200")
# Everything the one-step filter forwards, away from the defaults.
OTHER_PARAMETERS = {"AngleTolerance": 45.0, "AngleWeight": 0.5, "LengthWeight": 3.0, "SmoothHoleSplits": 2,
                    "SmoothingThreshold": 0.8, "SmoothingIterations": 20, "ComputeQuality": False,
                    "NumberOfThreads": 3}


def by_hand(polydata, element_size, **parameters):
    """The four stages chained by hand: the partitioner's and the mesher's outputs."""
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    marker.SetAngleTolerance(parameters.get("AngleTolerance", 60.0))
    diagram = vtkNotchDiagramBuilder()
    diagram.SetInputConnection(marker.GetOutputPort())
    diagram.SetDiagramType(parameters.get("DiagramType", vtkNotchDiagramBuilder.NOTCH))
    diagram.SetAngleWeight(parameters.get("AngleWeight", 0.25))
    diagram.SetLengthWeight(parameters.get("LengthWeight", 2.0))
    diagram.SetSmoothHoleSplits(parameters.get("SmoothHoleSplits", 4))
    diagram.SetNumberOfThreads(parameters.get("NumberOfThreads", 0))
    partitioner = vtkVirtualFacePartitioner()
    partitioner.SetInputConnection(diagram.GetOutputPort())
    mesher = vtkSubmapTFIMesher()
    mesher.SetInputConnection(partitioner.GetOutputPort())
    mesher.SetSmoothingThreshold(parameters.get("SmoothingThreshold", 0.5))
    mesher.SetSmoothingIterations(parameters.get("SmoothingIterations", 100))
    mesher.SetComputeQuality(parameters.get("ComputeQuality", True))
    mesher.SetNumberOfThreads(parameters.get("NumberOfThreads", 0))
    mesher.Update()
    return partitioner.GetOutput(), mesher.GetOutput()


def one_step(polydata, element_size, **parameters):
    """vtkSubmapMesh on the face, updated, with an ErrorLog on it."""
    mesh = vtkSubmapMesh()
    mesh.SetInputData(polydata)
    mesh.SetElementSize(element_size)
    for name, value in parameters.items():
        getattr(mesh, "Set" + name)(value)
    errors = ErrorLog(mesh)
    mesh.Update()
    return mesh, errors


class SameOutputs(unittest.TestCase):
    def assertSameArrays(self, actual, expected, where):
        names = sorted(expected.GetArrayName(i) for i in range(expected.GetNumberOfArrays()))
        self.assertEqual(sorted(actual.GetArrayName(i) for i in range(actual.GetNumberOfArrays())), names, where)
        for name in names:
            self.assertEqual(vtk_to_numpy(actual.GetArray(name)).tolist(),
                             vtk_to_numpy(expected.GetArray(name)).tolist(), where + " " + name)

    def assertSamePolyData(self, actual, expected, where):
        self.assertGreater(expected.GetNumberOfCells(), 0, where)
        self.assertEqual(vtk_to_numpy(actual.GetPoints().GetData()).tolist(),
                         vtk_to_numpy(expected.GetPoints().GetData()).tolist(), where + " points")
        for kind in ("Verts", "Lines", "Polys", "Strips"):
            mine, theirs = getattr(actual, "Get" + kind)(), getattr(expected, "Get" + kind)()
            for array in ("GetOffsetsArray", "GetConnectivityArray"):
                self.assertEqual(vtk_to_numpy(getattr(mine, array)()).tolist(),
                                 vtk_to_numpy(getattr(theirs, array)()).tolist(), where + " " + kind)
        self.assertSameArrays(actual.GetPointData(), expected.GetPointData(), where + " point data")
        self.assertSameArrays(actual.GetCellData(), expected.GetCellData(), where + " cell data")
        self.assertSameArrays(actual.GetFieldData(), expected.GetFieldData(), where + " field data")

    def check(self, name, **parameters):
        face = read(name)
        mesh, errors = one_step(face, ELEMENT_SIZE[name], **parameters)
        partition, expected = by_hand(face, ELEMENT_SIZE[name], **parameters)
        self.assertEqual(errors.messages, [])
        self.assertSamePolyData(mesh.GetOutput(0), expected, name + " mesh")
        self.assertSamePolyData(mesh.GetOutput(1), partition, name + " partition")

    def test_bundled_faces_with_defaults(self):
        for name in EQUALITY_FACES:
            with self.subTest(face=name):
                self.check(name)

    def test_other_parameters(self):
        for name in ("plate_circle_hole", "comb_6"):
            with self.subTest(face=name):
                self.check(name, **OTHER_PARAMETERS)

    def test_dent_diagram(self):
        self.check("plate_two_slots", DiagramType=vtkNotchDiagramBuilder.DENT)


class Errors(unittest.TestCase):
    def assertOneStageError(self, polydata, element_size, *words, **parameters):
        mesh, errors = one_step(polydata, element_size, **parameters)
        self.assertEqual(len(errors.messages), 1, errors.messages)
        for word in words:
            self.assertIn(word, errors.messages[0])
        self.assertEqual(mesh.GetOutput(0).GetNumberOfCells(), 0)
        self.assertEqual(mesh.GetOutput(1).GetNumberOfCells(), 0)

    def test_empty_input(self):
        self.assertOneStageError(vtkPolyData(), 5.0, "Concavity Marker: ", "The input is empty")

    def test_bad_element_size(self):
        self.assertOneStageError(read("l_shape"), -1.0, "Concavity Marker: ", "ElementSize")

    def test_minimum_rectangles_of_a_face_with_a_fillet(self):
        # Stage 2 refuses a face that is not rectilinear; stages 3 and 4 do not run.
        self.assertOneStageError(read("bracket_fillet"), 4.0, "Notch Diagram Builder: ",
                                 DiagramType=vtkNotchDiagramBuilder.MINIMUM_RECTANGLES)

    def test_error_after_a_good_run_empties_the_outputs(self):
        mesh, errors = one_step(read("l_shape"), 5.0)
        self.assertGreater(mesh.GetOutput().GetNumberOfCells(), 0)
        mesh.SetElementSize(0.0)
        mesh.Update()
        self.assertEqual(len(errors.messages), 1)
        self.assertEqual(mesh.GetOutput(0).GetNumberOfCells(), 0)
        self.assertEqual(mesh.GetOutput(1).GetNumberOfCells(), 0)


class EmptyPieces(unittest.TestCase):
    def test_an_empty_piece_of_several_is_no_error(self):
        # A reader asked for piece 1 of 2 of a one-piece file gives nothing, as on the second
        # rank of a parallel run; the whole file on piece 0 still meshes.
        from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
        marker = vtkConcavityMarker()
        mesh = vtkSubmapMesh()
        errors = ErrorLog(marker, mesh)
        for algorithm in (marker, mesh):
            reader = vtkXMLPolyDataReader()
            reader.SetFileName(os.path.join(DATA, "plate_two_slots.vtp"))
            algorithm.SetInputConnection(reader.GetOutputPort())
            algorithm.SetElementSize(5.0)
            algorithm.UpdatePiece(1, 2, 0)
            self.assertEqual(algorithm.GetOutput().GetNumberOfCells(), 0)
            algorithm.UpdatePiece(0, 2, 0)
            self.assertGreater(algorithm.GetOutput().GetNumberOfCells(), 0)
        self.assertEqual(errors.messages, [])


class ProgressAndAbort(unittest.TestCase):
    def test_progress_runs_from_zero_to_one(self):
        mesh = vtkSubmapMesh()
        mesh.SetInputData(read("plate_two_slots"))
        mesh.SetElementSize(5.0)
        reported = []
        mesh.AddObserver("ProgressEvent", lambda caller, event: reported.append(caller.GetProgress()))
        mesh.Update()
        self.assertEqual(reported[0], 0.0)
        self.assertEqual(reported[-1], 1.0)
        self.assertEqual(reported, sorted(reported))
        # Each stage moves the bar.
        self.assertGreater(len(set(reported)), 8)

    def test_abort_in_each_stage_leaves_empty_outputs_and_no_error(self):
        for threshold in (0.0, 0.1, 0.3, 0.5, 0.9):
            with self.subTest(abort_after=threshold):
                mesh = vtkSubmapMesh()
                mesh.SetInputData(read("plate_two_slots"))
                mesh.SetElementSize(5.0)
                errors = ErrorLog(mesh)

                def abort(caller, event, threshold=threshold):
                    if caller.GetProgress() >= threshold:
                        caller.SetAbortExecute(1)

                tag = mesh.AddObserver("ProgressEvent", abort)
                mesh.Update()
                self.assertEqual(errors.messages, [])
                self.assertEqual(mesh.GetOutput(0).GetNumberOfPoints(), 0)
                self.assertEqual(mesh.GetOutput(1).GetNumberOfPoints(), 0)
                # VTK leaves the flag set: the caller clears it to run again.
                mesh.RemoveObserver(tag)
                mesh.SetAbortExecute(0)
                mesh.Modified()
                mesh.Update()
                self.assertGreater(mesh.GetOutput(0).GetNumberOfCells(), 0)


class Parameters(unittest.TestCase):
    def test_ranges_are_clamped_as_in_the_stages(self):
        mesh = vtkSubmapMesh()
        for name, low, high in (("AngleTolerance", 0.0, 89.0), ("AngleWeight", 0.0, 10.0),
                                ("LengthWeight", 0.0, 100.0), ("DiagramType", 0, 2),
                                ("SmoothHoleSplits", 0, 16), ("SmoothingThreshold", 0.0, 1.0),
                                ("SmoothingIterations", 0, 10000), ("NumberOfThreads", 0, 256)):
            getattr(mesh, "Set" + name)(-5)
            self.assertEqual(getattr(mesh, "Get" + name)(), low, name)
            getattr(mesh, "Set" + name)(10 ** 6)
            self.assertEqual(getattr(mesh, "Get" + name)(), high, name)

    def test_print_self_prints_every_parameter(self):
        text = str(vtkSubmapMesh())
        for name in ("ElementSize", "AngleTolerance", "AngleWeight", "LengthWeight", "DiagramType",
                     "SmoothHoleSplits", "SmoothingThreshold", "SmoothingIterations", "NumberOfThreads",
                     "ComputeQuality"):
            self.assertIn(name + ":", text)

    def test_two_output_ports(self):
        self.assertEqual(vtkSubmapMesh().GetNumberOfOutputPorts(), 2)


if __name__ == "__main__":
    unittest.main()
