# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkVirtualFacePartitioner (stage 3) on every bundled face: the virtual faces tile the face
(their areas sum to the face's area), there are at most as many as the notch diagram's
PartCount,
and on orthogonal faces every one is convex with four logical sides.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList

from agstest import FACES, read, stages

ORTHOGONAL_FACES = ("l_shape", "t_shape", "u_shape", "plus", "h_shape", "staircase_5", "ortho_mixed",
                    "comb_6", "skyline_200", "plate_two_slots", "real_rooms_star_cgal")


def signed_area(points):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(points, points[1:] + points[:1]))


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class VirtualFaces(unittest.TestCase):
    def test_virtual_faces_tile_every_face(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                marked, diagram, partition = stages(read(face["name"]), face["element_size"])
                # Neighbours that merge into one convex face are merged (maximality), so there
                # may be fewer virtual faces than the diagram's PartCount.
                self.assertLessEqual(field(partition, "VirtualFaceCount"), field(diagram, "PartCount"))
                self.assertGreaterEqual(field(partition, "VirtualFaceCount"), 1)
                # The face's area from the stage-1 loops (the bundled faces lie in z = 0):
                # outer loops counter-clockwise, holes clockwise.
                loops, ids = [], marked.GetLines()
                cell = vtkIdList()
                ids.InitTraversal()
                while ids.GetNextCell(cell):
                    loops.append([marked.GetPoint(cell.GetId(k))[:2] for k in range(cell.GetNumberOfIds() - 1)])
                face_area = sum(signed_area(loop) for loop in loops)
                areas = partition.GetCellData().GetArray("Area")
                total = sum(areas.GetValue(i) for i in range(partition.GetNumberOfPolys()))
                self.assertAlmostEqual(total, face_area, delta=1e-9 * abs(face_area))
                self.assertTrue(all(areas.GetValue(i) > 0 for i in range(partition.GetNumberOfPolys())))

    def test_orthogonal_faces_give_convex_four_sided_parts(self):
        for face in FACES:
            if face["name"] not in ORTHOGONAL_FACES:
                continue
            with self.subTest(face=face["name"]):
                _, _, partition = stages(read(face["name"]), face["element_size"])
                data = partition.GetCellData()
                for i in range(partition.GetNumberOfPolys()):
                    self.assertEqual(data.GetArray("IsConvex").GetValue(i), 1)
                    self.assertEqual(data.GetArray("LogicalSides").GetValue(i), 4)

    def test_part_counts_within_the_bounds_of_eqn_2(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                _, _, partition = stages(read(face["name"]), face["element_size"])
                count = field(partition, "VirtualFaceCount")
                if field(partition, "ReflexCount") > 0 and face["loops"] == 1:
                    self.assertGreaterEqual(count, field(partition, "LowerBound"))
                    self.assertLessEqual(count, field(partition, "UpperBound"))


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
