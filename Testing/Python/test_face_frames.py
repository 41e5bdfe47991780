# SPDX-License-Identifier: GPL-3.0-or-later
"""Stage 1's record of the face frames (the field arrays FaceFrame and FaceFrameFaceId): one
frame per face, which stages 2 to 4 read their points with instead of finding the frame
again. Without the record (a stage-1 output made by hand) they find it themselves, to the
same output; points moved off the recorded plane after stage 1, and a record that does not
fit the faces, give one error naming it and an empty output.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy

from agstest import ErrorLog, faces_apart, read, skyline, stages, transformed
from artgallerysubmap import vtkNotchDiagramBuilder, vtkSubmapTFIMesher, vtkVirtualFacePartitioner

ELEMENT_SIZE = 5.0


def tilted(polydata):
    """The face turned out of the xy-plane and moved far from the origin."""
    turn = vtkTransform()
    turn.Translate(1.0e4, -3.0e3, 2.0e3)
    turn.RotateWXYZ(37.0, 1.0, 2.0, 0.5)
    return transformed(polydata, turn)


def without_record(polydata):
    """A copy without the FaceFrame record."""
    out = vtkPolyData()
    out.DeepCopy(polydata)
    out.GetFieldData().RemoveArray("FaceFrame")
    out.GetFieldData().RemoveArray("FaceFrameFaceId")
    return out


def with_field_array(polydata, name, values, components=1):
    """A copy whose field array `name` holds `values` instead (a new double array)."""
    out = vtkPolyData()
    out.DeepCopy(polydata)
    array = vtkDoubleArray()
    array.SetName(name)
    array.SetNumberOfComponents(components)
    for value in values:
        array.InsertNextValue(value)
    out.GetFieldData().RemoveArray(name)
    out.GetFieldData().AddArray(array)
    return out


def points_of(polydata):
    return vtk_to_numpy(polydata.GetPoints().GetData())


def run(algorithm, polydata):
    """The algorithm's output on `polydata` (a copy) and its error messages."""
    errors = ErrorLog(algorithm)
    algorithm.SetInputData(polydata)
    algorithm.Update()
    out = vtkPolyData()
    out.DeepCopy(algorithm.GetOutput())
    return out, errors.messages


def mesher():
    m = vtkSubmapTFIMesher()
    m.SetElementSize(ELEMENT_SIZE)
    return m


# Each later stage and what feeds it: stage 1's, 2's or 3's output (index into stages()).
LATER_STAGES = ((vtkNotchDiagramBuilder, 0), (vtkVirtualFacePartitioner, 1), (mesher, 2))


class Record(unittest.TestCase):
    def test_one_frame_per_face_by_face_id(self):
        append = vtkAppendPolyData()
        for face in faces_apart(("l_shape", "plate_circle_hole")):
            append.AddInputData(face)
        append.Update()
        marked = stages(append.GetOutput(), ELEMENT_SIZE)[0]
        fields = marked.GetFieldData()
        self.assertEqual(list(vtk_to_numpy(fields.GetArray("FaceFrameFaceId"))), [0, 1])
        frames = vtk_to_numpy(fields.GetArray("FaceFrame"))
        self.assertEqual(frames.shape, (2, 12))
        for frame in frames:
            # Faces in the xy-plane keep x and y as their axes, exactly.
            self.assertEqual(list(frame), [0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1])

    def test_the_frame_of_a_tilted_face_is_its_plane(self):
        marked = stages(tilted(read("l_shape")), ELEMENT_SIZE)[0]
        frame = vtk_to_numpy(marked.GetFieldData().GetArray("FaceFrame"))[0]
        origin, u, v, normal = frame[0:3], frame[3:6], frame[6:9], frame[9:12]
        for p in points_of(marked):
            self.assertLess(abs((p - origin) @ normal), 1e-9 * 1e4)
        self.assertAlmostEqual(u @ v, 0.0, places=12)
        self.assertAlmostEqual(u @ normal, 0.0, places=12)

    def test_the_stages_give_the_same_output_without_the_record(self):
        for name in ("l_shape", "plate_circle_hole", "plate_two_slots"):
            for face, tolerance in ((read(name), 0.0), (tilted(read(name)), 1e-9)):
                outputs = stages(face, ELEMENT_SIZE)
                for make, fed_by in LATER_STAGES:
                    with_record, errors = run(make(), outputs[fed_by])
                    self.assertEqual(errors, [])
                    found, errors = run(make(), without_record(outputs[fed_by]))
                    self.assertEqual(errors, [])
                    self.assertEqual(with_record.GetNumberOfCells(), found.GetNumberOfCells(), name)
                    self.assertGreater(found.GetNumberOfCells(), 0)
                    a, b = points_of(with_record), points_of(found)
                    self.assertEqual(a.shape, b.shape)
                    # Exactly the same in the xy-plane; within rounding when tilted, where the
                    # frame found from other points has another rounding of the normal.
                    self.assertLessEqual(abs(a - b).max(), tolerance * 1e4, (name, make))


def with_points(polydata, coordinates):
    """A copy whose points are `coordinates` (an n x 3 array)."""
    out = vtkPolyData()
    out.DeepCopy(polydata)
    out.GetPoints().SetData(numpy_to_vtk(coordinates.copy(), deep=1))
    return out


class AxisAlignedFaces(unittest.TestCase):
    def test_a_face_in_an_axis_aligned_plane_keeps_its_coordinates_exactly(self):
        # A 10^5-vertex skyline, whose Newell normal scaled by its reciprocal length was
        # (0, 0, 1 - 2^-53): every stage then moved its points by an ulp.
        face = skyline(100000)
        xy = points_of(face)
        for coordinates in (xy, xy[:, [2, 0, 1]] + [3.0, 0.0, 0.0], xy[:, [1, 2, 0]] - [0.0, 5.0, 0.0]):
            marked, _, partition = stages(with_points(face, coordinates), 1.0)
            frame = vtk_to_numpy(marked.GetFieldData().GetArray("FaceFrame"))[0]
            self.assertTrue(all(x in (0.0, 1.0, -1.0) for x in frame[3:]), frame)
            given = set(map(tuple, coordinates))
            for output in (marked, partition):
                self.assertLessEqual(given, set(map(tuple, points_of(output))))


class MovedPoints(unittest.TestCase):
    def test_points_moved_after_stage_one_are_refused(self):
        lift = vtkTransform()
        lift.Translate(0.0, 0.0, 1.0)
        turn = vtkTransform()
        turn.RotateX(10.0)
        slide = vtkTransform()
        slide.Translate(30.0, -20.0, 0.0)
        outputs = stages(read("plate_circle_hole"), ELEMENT_SIZE)
        for make, fed_by in LATER_STAGES:
            for move in (lift, turn):
                moved = transformed(outputs[fed_by], move)
                out, errors = run(make(), moved)
                self.assertEqual(len(errors), 1, (make, move.GetPosition(), errors))
                if make is mesher and move is turn:
                    # Turned by 10 degrees, the points lie farther from where stage 1's
                    # record of the input boundary puts them than two element sizes.
                    self.assertIn("from the point of the input boundary its LoopId", errors[0])
                else:
                    self.assertIn("lies off the plane of its frame in the FaceFrame field data", errors[0])
                    self.assertIn("face 0", errors[0])
                self.assertEqual(out.GetNumberOfPoints(), 0)
                self.assertEqual(out.GetFieldData().GetNumberOfArrays(), 0)
                if make is mesher:
                    continue  # it places boundary nodes on stage 1's record of the input, not moved
                # Without the record, the stage finds the moved face's frame itself.
                out, errors = run(make(), without_record(moved))
                self.assertEqual(errors, [])
                self.assertGreater(out.GetNumberOfCells(), 0)
            # Moved within the plane, the points stay in the recorded plane; the mesher,
            # which puts boundary nodes where stage 1's record of the input boundary says,
            # refuses points that lie far from there.
            out, errors = run(make(), transformed(outputs[fed_by], slide))
            if make is mesher:
                self.assertEqual(len(errors), 1, errors)
                self.assertIn("lies 36.0555 from the point of the input boundary its LoopId and "
                              "BoundaryParameter name", errors[0])
                self.assertIn("farther than 10, twice stage 1's ElementSize", errors[0])
                self.assertEqual(out.GetNumberOfPoints(), 0)
            else:
                self.assertEqual(errors, [])
                self.assertGreater(out.GetNumberOfCells(), 0)


class BadRecord(unittest.TestCase):
    def run_case(self, make, polydata, *words):
        out, errors = run(make(), polydata)
        self.assertEqual(len(errors), 1, errors)
        for word in words:
            self.assertIn(word, errors[0])
        self.assertEqual(out.GetNumberOfPoints(), 0)

    def test_a_record_that_does_not_fit_is_an_error_in_every_later_stage(self):
        outputs = stages(read("l_shape"), ELEMENT_SIZE)
        for make, fed_by in LATER_STAGES:
            given = outputs[fed_by]
            frame = list(vtk_to_numpy(given.GetFieldData().GetArray("FaceFrame"))[0])
            half = vtkPolyData()
            half.DeepCopy(given)
            half.GetFieldData().RemoveArray("FaceFrameFaceId")
            self.run_case(make, half, "FaceFrameFaceId and FaceFrame", "must both be there")
            self.run_case(make, with_field_array(given, "FaceFrame", frame[:9], 9),
                          "one id and 12 frame components per face")
            self.run_case(make, with_field_array(given, "FaceFrameFaceId", [7]),
                          "has no frame for face 0")
            self.run_case(make, with_field_array(given, "FaceFrameFaceId", [0.5]),
                          "face id 0.5, not a whole number")
            stretched = frame[:3] + [2.0 * x for x in frame[3:6]] + frame[6:]
            self.run_case(make, with_field_array(given, "FaceFrame", stretched, 12),
                          "not a right-handed orthonormal one")
            left_handed = frame[:9] + [-x for x in frame[9:]]
            self.run_case(make, with_field_array(given, "FaceFrame", left_handed, 12),
                          "not a right-handed orthonormal one")
            self.run_case(make, with_field_array(given, "FaceFrame", frame + frame, 12),
                          "one id and 12 frame components per face")
            twice = with_field_array(with_field_array(given, "FaceFrame", frame + frame, 12),
                                     "FaceFrameFaceId", [0, 0])
            self.run_case(make, twice, "give face 0 twice")


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
