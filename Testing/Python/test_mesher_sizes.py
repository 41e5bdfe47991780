# SPDX-License-Identifier: GPL-3.0-or-later
"""Per-edge sizes and frozen counts through the four stages (paper Fig. 14): the plus given as
one input cell per side, four of them with a TargetSize of their own beside the global size,
each in a chain of maps of its own; a square with a side frozen at 7 segments; frozen counts
that contradict each other.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import math
import unittest

import meshcheck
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


if __name__ == "__main__":
    unittest.main()
