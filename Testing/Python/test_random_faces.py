# SPDX-License-Identifier: GPL-3.0-or-later
"""Stages 1 to 3 on 1,000 random rectilinear faces with and without holes (fixed seeds):
no error, the virtual faces tile the face (areas sum to its area, and the partitioner's exact
check passes: each simple, none overlapping by the pairwise test (VerifyEveryPair), each
boundary sub-edge in one and each virtual edge in two), every one is convex, no edge is walked twice the same way, and no two
neighbours merge into one convex face. Parts need not have four logical sides here: between
reflex vertices one cell apart, eqn (5) prefers one slanted line to two orthogonal ones.
The minimum partition into rectangles (DiagramType MinimumRectangles) of every face gives
rectangles that tile it, never more than the notch diagram's parts where those are
rectangles too. 210 of them, with and without holes, give the same diagrams, all three,
moved by up to 10^6, turned about a random axis, or scaled by up to 10^±3.

And 500 random star-shaped polygons (general, sharp reflex vertices, no right angles), 200
of them with circular, rectangular and star-shaped holes: no error (but stage 1's, where a
hole reaches the outer loop), and no part keeps an angle the paper counts as reflex (above
270° − θ = 210°). And 1,000 of them, with and without holes, give the same split lines and
as many virtual faces moved far away, turned about a random axis and scaled by up to 10^±3
(with ElementSize scaled alike).

Run with pvpython, the build's python folder on PYTHONPATH."""
import random
import sys
import unittest
from collections import Counter

from vtkmodules.vtkCommonTransforms import vtkTransform

from agstest import ErrorLog, interior_angle, is_rectangle, polygons, transformed
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner
from face_families import random_star
from random_rectilinear import random_face
from test_notch_diagram import PLACEMENT_TOLERANCE, build_diagram, same_lines

FACES_WITHOUT_HOLES = 700
FACES_WITH_HOLES = 300
PLACED_FACES = 210


def random_placements(rng):
    """A translation by up to 10^6, a turn about a random axis and a scaling by up to
    10^±3: (name, vtkTransform, scale) each."""
    moved, turned, scaled = vtkTransform(), vtkTransform(), vtkTransform()
    moved.Translate(*[rng.uniform(-1e6, 1e6) for _ in range(3)])
    turned.RotateWXYZ(rng.uniform(0, 360), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
    scale = 10 ** rng.uniform(-3, 3)
    scaled.Scale(scale, scale, scale)
    return (("moved", moved, 1.0), ("turned", turned, 1.0), ("scaled", scaled, scale))


def area(loop):
    return 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(loop, loop[1:] + loop[:1]))


class RandomFaces(unittest.TestCase):
    def setUp(self):
        self.marker = vtkConcavityMarker()
        self.marker.SetElementSize(0.5)
        self.diagram = vtkNotchDiagramBuilder()
        self.diagram.SetInputConnection(self.marker.GetOutputPort())
        self.partition = vtkVirtualFacePartitioner()
        self.partition.SetInputConnection(self.diagram.GetOutputPort())
        self.partition.VerifyEveryPairOn()
        self.rectangles_diagram = vtkNotchDiagramBuilder()
        self.rectangles_diagram.SetDiagramType(vtkNotchDiagramBuilder.MINIMUM_RECTANGLES)
        self.rectangles_diagram.SetInputConnection(self.marker.GetOutputPort())
        self.rectangles = vtkVirtualFacePartitioner()
        self.rectangles.SetInputConnection(self.rectangles_diagram.GetOutputPort())
        self.rectangles.VerifyEveryPairOn()
        self.errors = ErrorLog(self.marker, self.diagram, self.partition, self.rectangles_diagram,
                               self.rectangles)

    def check(self, seed, holes, **shape):
        face, loops = random_face(seed, holes=holes, **shape)
        self.assertEqual(len(loops) > 1, holes > 0, "seed %d: holes as asked" % seed)
        self.marker.SetInputData(face)
        self.partition.Update()
        self.rectangles.Update()
        self.assertEqual(self.errors.messages, [], "seed %d" % seed)
        self.assertTrue(self.partition.GetVerifyPartition() and self.partition.GetVerifyEveryPair())
        out = self.partition.GetOutput()
        data = out.GetCellData()
        parts = polygons(out)
        first = out.GetNumberOfCells() - len(parts)  # lines come before polygons
        total = sum(data.GetArray("Area").GetValue(first + i) for i in range(len(parts)))
        self.assertAlmostEqual(total, sum(area(loop) for loop in loops), delta=1e-9 * total, msg="seed %d" % seed)
        for i in range(len(parts)):
            self.assertEqual(data.GetArray("IsConvex").GetValue(first + i), 1, "seed %d" % seed)
        rectangles = self.rectangles.GetOutput()
        self.assertTrue(all(is_rectangle(rectangles, p) for p in polygons(rectangles)), "seed %d" % seed)
        if all(is_rectangle(out, p) for p in parts):
            self.assertLessEqual(rectangles.GetNumberOfPolys(), len(parts), "seed %d" % seed)
        # Every edge of the polygons is used once from each side, but the boundary's, once.
        uses = Counter()
        for polygon in parts:
            for a, b in zip(polygon, polygon[1:] + polygon[:1]):
                uses[(a, b)] += 1
        for (a, b), count in uses.items():
            self.assertEqual(count, 1, "seed %d: edge %d-%d walked twice the same way" % (seed, a, b))
        # Maximality: no two neighbours across a virtual edge merge into one convex face,
        # that is, at one end or the other of their common edge their angles sum above 180.
        angle_at, owner = {}, {}
        for p, polygon in enumerate(parts):
            for k, v in enumerate(polygon):
                angle_at[(p, v)] = interior_angle(out.GetPoint(polygon[k - 1]), out.GetPoint(v),
                                                  out.GetPoint(polygon[(k + 1) % len(polygon)]))
            for a, b in zip(polygon, polygon[1:] + polygon[:1]):
                owner[(a, b)] = p
        for (a, b), p in owner.items():
            q = owner.get((b, a))
            if q is None or q < p:
                continue
            mergeable = all(angle_at[(p, v)] + angle_at[(q, v)] <= 180.0 + 1e-6 for v in (a, b))
            self.assertFalse(mergeable, "seed %d: virtual faces %d and %d merge into a convex face" % (seed, p, q))

    def test_faces_without_holes(self):
        for seed in range(FACES_WITHOUT_HOLES):
            self.check(seed, holes=0)

    def test_faces_with_holes(self):
        # Larger clusters, so that every face has one or two holes.
        for seed in range(FACES_WITH_HOLES):
            self.check(10000 + seed, holes=2, size=12, cells=90)

    def test_moving_turning_or_scaling_changes_no_split_line(self):
        # Each alone, with every diagram. Ties on this grid of whole numbers once went by
        # rounding: candidates at exactly the search radius, extensions along a boundary
        # edge (their crossing with it was noise), equally long segments and cuts for the
        # minimum rectangles. Of these 3,780 diagrams, 10 notch, 2 dent and 387
        # minimum-rectangle ones changed (the last with the same count). All three together,
        # a face 10^-3 the size at 10^6 from the origin keeps about ten significant digits,
        # too few for such ties.
        for seed in range(PLACED_FACES):
            for holes in (0, 2):
                face, _ = random_face(seed, holes=holes)
                for diagram_type in (vtkNotchDiagramBuilder.NOTCH, vtkNotchDiagramBuilder.DENT,
                                     vtkNotchDiagramBuilder.MINIMUM_RECTANGLES):
                    reference = build_diagram(face, 0.5, diagram_type).end_points()
                    for name, transform, scale in random_placements(random.Random(5000 + seed)):
                        with self.subTest(seed=seed, holes=holes, diagram_type=diagram_type, placement=name):
                            moved = build_diagram(transformed(face, transform), 0.5 * scale, diagram_type)
                            same_lines(self, reference, moved.end_points(), transform,
                                       PLACEMENT_TOLERANCE * moved.output.GetLength())


STAR_FACES = 300
STAR_FACES_WITH_HOLES = 200
PLACED_STAR_FACES = 1000


class RandomStarFaces(unittest.TestCase):
    def setUp(self):
        self.marker = vtkConcavityMarker()
        self.marker.SetElementSize(5.0)
        diagram = vtkNotchDiagramBuilder()
        diagram.SetInputConnection(self.marker.GetOutputPort())
        self.partition = vtkVirtualFacePartitioner()
        self.partition.SetInputConnection(diagram.GetOutputPort())
        self.errors = ErrorLog(self.marker, diagram, self.partition)
        self.reflex_limit = 270.0 - self.marker.GetAngleTolerance()

    def check(self, seed, holes):
        self.errors.messages.clear()
        self.marker.SetInputData(random_star(seed, holes))
        self.partition.Update()
        if holes and self.errors.messages and "touch or cross" in self.errors.messages[0]:
            return  # a hole that reaches the outer loop: stage 1 says so, as it should
        self.assertEqual(self.errors.messages, [], "seed %d" % seed)
        out = self.partition.GetOutput()
        self.assertGreater(out.GetNumberOfPolys(), 0, "seed %d" % seed)
        for polygon in polygons(out):
            corners = [out.GetPoint(i) for i in polygon]
            for k, here in enumerate(corners):
                angle = interior_angle(corners[k - 1], here, corners[(k + 1) % len(corners)])
                self.assertLessEqual(angle, self.reflex_limit, "seed %d: a reflex angle left at %s" % (seed, here))

    def test_every_reflex_vertex_is_resolved(self):
        for seed in range(STAR_FACES):
            self.check(seed, holes=False)

    def test_every_reflex_vertex_is_resolved_with_holes(self):
        for seed in range(STAR_FACES_WITH_HOLES):
            self.check(20000 + seed, holes=True)

    def virtual_faces(self, face, element_size):
        self.marker.SetInputData(face)
        self.marker.SetElementSize(element_size)
        self.partition.Update()
        count = self.partition.GetOutput().GetFieldData().GetArray("VirtualFaceCount")
        return count.GetValue(0) if count else None

    def test_placement_changes_no_split_line_and_no_part_count(self):
        # Searches once reached by the sector's bounding box rather than its radius, so pairs
        # and the corners of constrained edges came and went as the face turned: the pairs
        # changed 12 of the first 600 counts, the corners 5 of the other 1,400.
        for seed in range(PLACED_STAR_FACES):
            rng = random.Random(1000 + seed)
            move = vtkTransform()
            move.Translate(*[rng.uniform(-1e6, 1e6) for _ in range(3)])
            move.RotateWXYZ(rng.uniform(0, 360), rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1))
            scale = 10 ** rng.uniform(-3, 3)
            move.Scale(scale, scale, scale)
            for holes in (False, True):
                face = random_star(seed, holes)
                here = self.virtual_faces(face, 5.0)
                if here is None:
                    continue  # a hole that reaches the outer loop
                moved = transformed(face, move)
                self.assertEqual(self.virtual_faces(moved, 5.0 * scale), here, "seed %d, holes %s" % (seed, holes))
                with self.subTest(seed=seed, holes=holes):
                    lines = build_diagram(moved, 5.0 * scale)
                    same_lines(self, build_diagram(face, 5.0).end_points(), lines.end_points(), move,
                               PLACEMENT_TOLERANCE * lines.output.GetLength())


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
