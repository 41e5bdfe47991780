# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkVirtualFacePartitioner (stage 3) on every bundled face: the virtual faces tile the face
(their areas sum to the face's area, and the partitioner's exact check passes, with the
pairwise overlap test on every pair), there are at
most as many as the notch diagram's PartCount and as many as faces.json expects, and on
orthogonal faces every one is convex with four logical sides. The minimum partition into
rectangles (DiagramType MinimumRectangles) gives rectangles, never more than the notch
diagram's parts. VirtualFaceColor tells neighbours apart with a few colours, and the mesh
keeps them.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList

from artgallerysubmap import vtkNotchDiagramBuilder, vtkSubmapTFIMesher, vtkVirtualFacePartitioner

from agstest import FACES, is_rectangle, polygons, read, stages

# real_rooms_star_cgal has a 45-degree edge: orthogonal enough for four-sided parts, but not
# rectilinear.
RECTILINEAR_FACES = ("l_shape", "t_shape", "u_shape", "plus", "h_shape", "staircase_5", "ortho_mixed",
                     "comb_6", "skyline_200", "plate_two_slots")
ORTHOGONAL_FACES = ("l_shape", "t_shape", "u_shape", "plus", "h_shape", "staircase_5", "ortho_mixed",
                    "comb_6", "skyline_200", "plate_two_slots", "real_rooms_star_cgal")


# faces.json expects 3 virtual faces on arrow; the method gives 2, which is eqn (2)'s lower
# bound r/2 + 1 for its two reflex vertices: the line x = 60 joins them, resolves both
# (eqn 6) and leaves a rectangle and a triangle, both convex. Three parts would come from
# projecting each vertex on its own (see docs/BENCHMARKS.md).
EXPECTED_PARTS_OVERRIDES = {"arrow": (2, 2)}


def signed_area(points):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(points, points[1:] + points[:1]))


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


class VirtualFaces(unittest.TestCase):
    def test_virtual_faces_tile_every_face(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                marked, diagram, partition = stages(read(face["name"]), face["element_size"],
                                                    verify_every_pair=True)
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

    def test_part_counts_as_faces_json_expects(self):
        for face in FACES:
            expected = EXPECTED_PARTS_OVERRIDES.get(face["name"], face.get("expected_virtual_faces"))
            if expected is None:
                continue
            with self.subTest(face=face["name"]):
                _, _, partition = stages(read(face["name"]), face["element_size"])
                count = field(partition, "VirtualFaceCount")
                self.assertGreaterEqual(count, expected[0])
                self.assertLessEqual(count, expected[1])

    def test_minimum_rectangles_are_rectangles_and_no_more_than_rectangular_notch_parts(self):
        for face in FACES:
            if face["name"] not in RECTILINEAR_FACES:
                continue
            with self.subTest(face=face["name"]):
                _, _, notch = stages(read(face["name"]), face["element_size"])
                _, _, rectangles = stages(read(face["name"]), face["element_size"],
                                          vtkNotchDiagramBuilder.MINIMUM_RECTANGLES)
                self.assertTrue(all(is_rectangle(rectangles, p) for p in polygons(rectangles)))
                # Where the notch diagram's parts are rectangles too, they can only be as
                # many or more (on ortho_mixed a slanted pair line makes 7 convex
                # quadrilaterals where 8 rectangles are the least).
                if all(is_rectangle(notch, p) for p in polygons(notch)):
                    self.assertLessEqual(field(rectangles, "VirtualFaceCount"), field(notch, "VirtualFaceCount"))

    def test_part_counts_within_the_bounds_of_eqn_2(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                _, _, partition = stages(read(face["name"]), face["element_size"])
                count = field(partition, "VirtualFaceCount")
                if field(partition, "ReflexCount") > 0 and face["loops"] == 1:
                    self.assertGreaterEqual(count, field(partition, "LowerBound"))
                    self.assertLessEqual(count, field(partition, "UpperBound"))

    def test_neighbours_have_different_colours_and_the_mesh_keeps_them(self):
        """VirtualFaceColor, what stages 3 and 4 are shown by: virtual faces sharing an edge
        differ, a few colours do (at most 6 on planar faces), the first virtual face has
        colour 0, and each quad of the mesh has its virtual face's colour."""
        for face in FACES:
            with self.subTest(face=face["name"]):
                _, _, partition = stages(read(face["name"]), face["element_size"])
                data = partition.GetCellData()
                self.assertEqual(data.GetScalars().GetName(), "VirtualFaceColor")
                colors = data.GetArray("VirtualFaceColor")
                ids = data.GetArray("VirtualFaceId")
                color_of = {ids.GetValue(i): colors.GetValue(i) for i in range(partition.GetNumberOfPolys())}
                self.assertEqual(color_of[0], 0)
                self.assertLessEqual(max(color_of.values()), 5)
                faces_of_edge = {}
                for p, polygon in enumerate(polygons(partition)):
                    for a, b in zip(polygon, polygon[1:] + polygon[:1]):
                        faces_of_edge.setdefault((min(a, b), max(a, b)), set()).add(p)
                for edge, sharing in faces_of_edge.items():
                    shared = sorted(colors.GetValue(p) for p in sharing)
                    self.assertEqual(len(shared), len(set(shared)), "edge %s" % (edge,))
                mesher = vtkSubmapTFIMesher()
                mesher.SetInputData(partition)
                mesher.Update()
                mesh = mesher.GetOutput().GetCellData()
                self.assertEqual(mesh.GetScalars().GetName(), "VirtualFaceColor")
                for q in range(mesher.GetOutput().GetNumberOfCells()):
                    self.assertEqual(mesh.GetArray("VirtualFaceColor").GetValue(q),
                                     color_of[mesh.GetArray("VirtualFaceId").GetValue(q)])

    def test_show_virtual_edges_adds_the_lines_in_front(self):
        """With ShowVirtualEdges, the diagram's split lines and bridges come first as line
        cells (cell data -1, IsConvex 0); the polygons and their data are unchanged."""
        names = ("VirtualFaceId", "VirtualFaceColor", "LogicalSides", "IsConvex", "Area", "FaceId")
        for name in ("plate_two_slots", "plate_circle_hole", "comb_6"):
            with self.subTest(face=name):
                face = next(f for f in FACES if f["name"] == name)
                _, diagram, plain = stages(read(name), face["element_size"])
                shown = vtkVirtualFacePartitioner()
                shown.SetInputData(diagram)
                shown.ShowVirtualEdgesOn()
                shown.Update()
                out = shown.GetOutput()
                lines = out.GetNumberOfLines()
                self.assertEqual(lines, field(diagram, "SplitLineCount") + field(diagram, "BridgeCount"))
                self.assertGreater(lines, 0)
                self.assertEqual(polygons(out), polygons(plain))
                for array in names:
                    values = out.GetCellData().GetArray(array)
                    expected = plain.GetCellData().GetArray(array)
                    self.assertEqual(values.GetNumberOfTuples(), lines + plain.GetNumberOfPolys())
                    line_value = 0 if array == "IsConvex" else -1
                    self.assertTrue(all(values.GetValue(i) == line_value for i in range(lines)), array)
                    self.assertEqual([values.GetValue(lines + i) for i in range(plain.GetNumberOfPolys())],
                                     [expected.GetValue(i) for i in range(plain.GetNumberOfPolys())], array)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
