# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkConcavityMarker on every bundled face, through the Python-wrapped module.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform

from agstest import FACES, read, transformed
from artgallerysubmap import vtkConcavityMarker

REFLEX, CORNER, VIRTUAL = 2, 1, 3


def mark(polydata, element_size):
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    marker.Update()
    return marker.GetOutput()


def field(output, name):
    return output.GetFieldData().GetArray(name).GetValue(0)


def kinds(output):
    array = output.GetPointData().GetArray("VertexKind")
    return [array.GetValue(i) for i in range(array.GetNumberOfTuples())]


def is_polygonal(face):
    # The fillet and circle faces have faceted arcs: bends, not corners.
    return face["name"] not in ("bracket_fillet", "l_fillet", "plate_circle_hole", "real_gmsh_t4_face")


class FacesJson(unittest.TestCase):
    def test_reflex_corners_match_faces_json(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                out = mark(read(face["name"]), face["element_size"])
                self.assertEqual(field(out, "ReflexCornerCount"), face["reflex_corners"])
                if is_polygonal(face):
                    self.assertEqual(field(out, "ReflexCount"), face["reflex_corners"])
                    self.assertEqual(field(out, "VirtualReflexCount"), 0)
                loop_ids = out.GetPointData().GetArray("LoopId")
                self.assertEqual(len({loop_ids.GetValue(i) for i in range(loop_ids.GetNumberOfTuples())}),
                                 face["loops"])

    def test_bends_of_faceted_arcs_at_the_suggested_size(self):
        # What the paper's rule gives on the faceted arcs at faces.json's element size:
        # the detection spacing is too fine for the fillet of bracket_fillet (phi ~ 196 deg)
        # and for the circular hole (phi ~ 193 deg) to reach 210 deg; the gmsh face's arcs
        # are convex; the l_fillet bend at size 12 is concave enough (phi ~ 223 deg).
        expected_virtual = {"bracket_fillet": 0, "plate_circle_hole": 0, "real_gmsh_t4_face": 0, "l_fillet": 1}
        for face in FACES:
            if face["name"] in expected_virtual:
                with self.subTest(face=face["name"]):
                    out = mark(read(face["name"]), face["element_size"])
                    self.assertEqual(field(out, "VirtualReflexCount"), expected_virtual[face["name"]])


class Bends(unittest.TestCase):
    def test_l_fillet_one_virtual_vertex_at_12_none_at_1(self):
        coarse = mark(read("l_fillet"), 12)
        self.assertEqual(kinds(coarse).count(VIRTUAL), 1)
        self.assertEqual(field(coarse, "ReflexCount"), 1)
        point = coarse.GetPoint(kinds(coarse).index(VIRTUAL))
        # On the arc of radius 10 around (30, 30), within the facets' chord error.
        self.assertAlmostEqual(math.hypot(point[0] - 30, point[1] - 30), 10, delta=0.2)
        angle = coarse.GetPointData().GetArray("InteriorAngle").GetValue(kinds(coarse).index(VIRTUAL))
        self.assertGreater(angle, 210)
        fine = mark(read("l_fillet"), 1)
        self.assertEqual(kinds(fine).count(VIRTUAL), 0)
        self.assertEqual(field(fine, "ReflexCount"), 0)


class Holes(unittest.TestCase):
    def test_plate_two_slots_hole_corners_are_reflex(self):
        out = mark(read("plate_two_slots"), 5)
        loop_ids = out.GetPointData().GetArray("LoopId")
        angles = out.GetPointData().GetArray("InteriorAngle")
        by_loop = {}
        for i, kind in enumerate(kinds(out)):
            if kind in (CORNER, REFLEX):
                by_loop.setdefault(loop_ids.GetValue(i), []).append((kind, angles.GetValue(i)))
        self.assertEqual(sorted(len(v) for v in by_loop.values()), [4, 4, 4])
        self.assertTrue(all(k == CORNER and abs(a - 90) < 1e-6 for k, a in by_loop[0]))
        for hole in (1, 2):
            self.assertTrue(all(k == REFLEX and abs(a - 270) < 1e-6 for k, a in by_loop[hole]))
        self.assertEqual(field(out, "ReflexCount"), 8)
        self.assertEqual(field(out, "FaceCount"), 1)


class OpenPolylines(unittest.TestCase):
    def test_segments_in_any_order_and_direction_join_into_the_loop(self):
        # As vtkFeatureEdges or a CAD edge list gives a boundary: one 2-point line per edge.
        face = read("plate_two_slots")
        segments = vtkCellArray()
        loops = face.GetLines()
        loops.InitTraversal()
        cell = vtkIdList()
        while loops.GetNextCell(cell):
            ids = [cell.GetId(i) for i in range(cell.GetNumberOfIds())]
            for k, (a, b) in enumerate(zip(ids, ids[1:])):
                segments.InsertNextCell(2, (b, a) if k % 2 else (a, b))
        shuffled = vtkCellArray()
        count = segments.GetNumberOfCells()
        for c in [(7 * i) % count for i in range(count)]:  # 7 is coprime with the 12 edges
            segments.GetCellAtId(c, cell)
            shuffled.InsertNextCell(2, (cell.GetId(0), cell.GetId(1)))
        pieces = vtkPolyData()
        pieces.SetPoints(face.GetPoints())
        pieces.SetLines(shuffled)
        joined = mark(pieces, 5)
        reference = mark(face, 5)
        self.assertEqual(joined.GetNumberOfLines(), 3)
        for counter in ("ReflexCount", "CornerCount", "FaceCount"):
            self.assertEqual(field(joined, counter), field(reference, counter))
        self.assertEqual(sorted(kinds(joined)), sorted(kinds(reference)))


class Invariance(unittest.TestCase):
    """Rotated, translated, scaled and moved to x = 5: same counts and VertexKind sequence."""

    CASES = [("plate_two_slots", 5), ("l_fillet", 12), ("bracket_fillet", 4), ("comb_6", 5), ("arrow", 5)]

    def check(self, transform, scale):
        for name, size in self.CASES:
            with self.subTest(face=name):
                reference = mark(read(name), size)
                moved = mark(transformed(read(name), transform), size * scale)
                self.assertEqual(kinds(moved), kinds(reference))
                for counter in ("ReflexCount", "ReflexCornerCount", "VirtualReflexCount", "CornerCount"):
                    self.assertEqual(field(moved, counter), field(reference, counter))

    def test_rotated_30_degrees_and_translated(self):
        transform = vtkTransform()
        transform.Translate(13.5, -7.25, 42.0)
        transform.RotateWXYZ(30, 1, 2, 3)
        self.check(transform, 1.0)

    def test_scaled(self):
        for scale in (1e-3, 1e3):
            transform = vtkTransform()
            transform.Scale(scale, scale, scale)
            self.check(transform, scale)

    def test_in_plane_x_equals_5(self):
        transform = vtkTransform()
        transform.Translate(5, 0, 0)
        transform.RotateY(90)
        self.check(transform, 1.0)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
