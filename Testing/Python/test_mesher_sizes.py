# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-edge sizes and frozen counts through the four stages (paper Fig. 14): the plus given as
one input cell per side, four of them with a TargetSize of their own beside the global size,
each in a chain of maps of its own; a square with a side frozen at 7 segments; frozen counts
that contradict each other; a plate with a bolt circle, whose chains of maps hold long edges
to the holes' short arcs.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import math
import unittest

from vtkmodules.util.numpy_support import vtk_to_numpy

import meshcheck
from agstest import clockwise_circle
from random_rectilinear import loops_polydata
from test_input_boundary import polyline_face
from test_mesher import Pipeline

PLUS = [(20, 0), (40, 0), (40, 20), (60, 20), (60, 40), (40, 40), (40, 60), (20, 60), (20, 40),
        (0, 40), (0, 20), (20, 20)]
GLOBAL_SIZE = 5.0
#: Segment k runs from PLUS[k] to PLUS[k + 1].
SIZES = {0: 2.0, 2: 4.0, 8: 2.5, 9: 1.25}


def sides(outline):
    return [[outline[k], outline[(k + 1) % len(outline)]] for k in range(len(outline))]


def mesh_of(face, element_size):
    pipeline = Pipeline()
    return pipeline.mesh(face, element_size), pipeline.errors.messages


def spacings_along(mesh, start, end):
    """The distances between consecutive mesh boundary nodes on the segment start-end."""
    length = math.dist(start, end)
    along = []
    for i in meshcheck.boundary_points(mesh):
        p = mesh.GetPoint(i)[:2]
        t = ((p[0] - start[0]) * (end[0] - start[0]) + (p[1] - start[1]) * (end[1] - start[1])) / length ** 2
        foot = (start[0] + t * (end[0] - start[0]), start[1] + t * (end[1] - start[1]))
        if -1e-12 <= t <= 1 + 1e-12 and math.dist(p, foot) < 1e-9 * length:
            along.append(t * length)
    along.sort()
    return [b - a for a, b in zip(along, along[1:])]


class Sizes(unittest.TestCase):
    def test_each_sized_edge_keeps_its_size_and_its_neighbours_grade(self):
        face = polyline_face(sides(PLUS), {"TargetSize": [SIZES.get(k, 0.0) for k in range(len(PLUS))]})
        mesh, errors = mesh_of(face, GLOBAL_SIZE)
        self.assertEqual(errors, [])
        summary = meshcheck.summary(mesh, face)
        self.assertTrue(summary["conforming"])
        self.assertGreater(summary["min_scaled_jacobian"], 0.0)
        self.assertLess(summary["max_boundary_distance"], 1e-9)
        for k, size in SIZES.items():
            spacings = spacings_along(mesh, PLUS[k], PLUS[(k + 1) % len(PLUS)])
            self.assertTrue(spacings, k)
            for spacing in spacings:
                self.assertAlmostEqual(spacing / size, 1.0, delta=0.1, msg="segment %d" % k)
        # The left arm's bottom (segment 10) grades from the 1.25 of its left neighbour to
        # the global size at the reflex corner.
        graded = spacings_along(mesh, PLUS[10], PLUS[11])
        self.assertLess(graded[0], 0.5 * graded[-1])
        self.assertEqual(graded, sorted(graded))

    def test_a_frozen_edge_keeps_its_count(self):
        square = [(0, 0), (30, 0), (30, 20), (0, 20)]
        face = polyline_face(sides(square), {"FrozenCount": [7, 0, 0, 0]})
        mesh, errors = mesh_of(face, GLOBAL_SIZE)
        self.assertEqual(errors, [])
        self.assertEqual(len(spacings_along(mesh, square[0], square[1])), 7)
        self.assertEqual(len(spacings_along(mesh, square[2], square[3])), 7)  # the opposite side
        self.assertLess(meshcheck.summary(mesh)["max_angle_deviation"], 1e-9)

    def test_contradicting_frozen_counts_are_an_error(self):
        square = [(0, 0), (30, 0), (30, 20), (0, 20)]
        face = polyline_face(sides(square), {"FrozenCount": [7, 0, 5, 0]})
        mesh, errors = mesh_of(face, GLOBAL_SIZE)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("frozen", errors[0])
        self.assertIn("opposite sides", errors[0])
        self.assertEqual(mesh.GetNumberOfCells(), 0)

    def test_a_frozen_count_past_what_a_mesh_can_have_is_an_error(self):
        square = [(0, 0), (30, 0), (30, 20), (0, 20)]
        face = polyline_face(sides(square), {"FrozenCount": [1e12, 0, 0, 0]})
        mesh, errors = mesh_of(face, GLOBAL_SIZE)
        self.assertEqual(len(errors), 1, errors)
        self.assertIn("input cell 0 has a FrozenCount", errors[0])
        self.assertEqual(mesh.GetNumberOfCells(), 0)


def bolt_circle_plate(holes=6, circle=20.0, radius=3.0, side=200.0):
    """A square plate with `holes` round holes on a circle around one of radius 8."""
    c = side / 2
    angles = [2 * math.pi * i / holes for i in range(holes)]
    return loops_polydata([[(0, 0), (side, 0), (side, side), (0, side)]] +
                          [clockwise_circle(c + circle * math.cos(a), c + circle * math.sin(a), radius)
                           for a in angles] + [clockwise_circle(c, c, 8.0)])


class HeldDownEdges(unittest.TestCase):
    def test_the_faces_beside_a_bolt_circle_keep_a_share_of_their_quads(self):
        # The corner faces of the plate (90 x 83, a hole's quarter arc at one corner) are in
        # chains of maps with the holes' arcs; their long edges got 2 to 6 cells at size 2
        # (10 to 26 quads each, 426 in all where some 9,900 are due) before their counts were
        # held to at least half their targets.
        element_size = 2.0
        mesh, errors = mesh_of(bolt_circle_plate(), element_size)
        self.assertEqual(errors, [])
        summary = meshcheck.summary(mesh)
        self.assertTrue(summary["conforming"])
        self.assertGreater(summary["min_scaled_jacobian"], 0.0)
        faces = vtk_to_numpy(mesh.GetCellData().GetArray("VirtualFaceId"))
        areas = {}
        for c in range(mesh.GetNumberOfCells()):
            corners = [mesh.GetPoint(mesh.GetCell(c).GetPointId(k)) for k in range(4)]
            area = 0.5 * abs(sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(corners, corners[1:] + corners[:1])))
            areas.setdefault(int(faces[c]), []).append(area)
        shares = {f: len(a) / (sum(a) / element_size ** 2) for f, a in areas.items()}
        self.assertGreater(mesh.GetNumberOfCells() / (sum(map(sum, areas.values())) / element_size ** 2), 0.3)
        for f, share in shares.items():
            self.assertGreater(share, 0.25, "virtual face %d" % f)


if __name__ == "__main__":
    unittest.main()
