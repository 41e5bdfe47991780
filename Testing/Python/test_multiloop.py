# SPDX-License-Identifier: GPL-3.0-or-later
"""Multiloop faces in the Notch Diagram Builder (paper 5.5): smooth holes split in four along
the face's principal directions, every hole joined to the outer loop by split lines and
bridges that cross nothing, on the bundled plates and on a plate with a 10 x 10 grid of holes;
the joined loop (ShowJoinedLoop) visits every loop and walks each joining line there and
back; the Virtual Face Partitioner cuts every such face into single-loop virtual faces that
pass its exact partition check.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog, clockwise_circle, polygons, read, transformed
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner
from random_rectilinear import loops_polydata
from test_notch_diagram import Face, boundary_problem, build_diagram, cross, sub

SPLIT_LINE, BRIDGE, JOINED_LOOP = 1, 2, 4  # EdgeKind
VIRTUAL_REFLEX = 3  # VertexKind


def plate_with_hole_grid(count, pitch, hole):
    """A square plate with count x count square holes of side `hole`, `pitch` apart."""
    points = vtkPoints()
    cells = vtkCellArray()

    def add_loop(corners):
        ids = [points.InsertNextPoint(x, y, 0.0) for x, y in corners]
        cells.InsertNextCell(len(ids) + 1, ids + ids[:1])

    side = count * pitch + pitch
    add_loop([(0, 0), (side, 0), (side, side), (0, side)])
    for i in range(count):
        for j in range(count):
            x, y = pitch * (i + 1) - hole / 2, pitch * (j + 1) - hole / 2
            add_loop([(x, y), (x, y + hole), (x + hole, y + hole), (x + hole, y)])  # clockwise
    plate = vtkPolyData()
    plate.SetPoints(points)
    plate.SetLines(cells)
    return plate


def plate_with_round_hole_block(count, pitch, radius, side):
    """A square plate `side` wide with a count x count block of round holes, `pitch` apart,
    in its middle."""
    first = side / 2 - pitch * (count - 1) / 2
    return loops_polydata([[(0, 0), (side, 0), (side, side), (0, side)]] +
                          [clockwise_circle(first + pitch * i, first + pitch * j, radius)
                           for i in range(count) for j in range(count)])


class Joined:
    """The loops, split lines and bridges of a one-face diagram output."""

    def __init__(self, output):
        self.output = output
        data = output.GetCellData()
        kinds, loop_ids = data.GetArray("EdgeKind"), output.GetPointData().GetArray("LoopId")
        self.loop_of = lambda i: loop_ids.GetValue(i)
        self.loops, self.lines = [], []  # lines: (start id, end id, EdgeKind)
        self.bridge_cells = []  # point ids of each bridge, end to end
        self.joining_cells = []  # point ids of each line between two loops, end to end
        self.joined_loops = []
        cells, ids = output.GetLines(), vtkIdList()
        cells.InitTraversal()
        cell = output.GetNumberOfVerts()
        while cells.GetNextCell(ids):
            points = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
            kind = kinds.GetValue(cell)
            if kind == 0:
                self.loops.append(points[:-1])
            elif kind in (SPLIT_LINE, BRIDGE):
                self.lines.append((points[0], points[-1], kind))
                if kind == BRIDGE:
                    self.bridge_cells.append(points)
                if loop_ids.GetValue(points[0]) != loop_ids.GetValue(points[-1]):
                    self.joining_cells.append(points)
            elif kind == JOINED_LOOP:
                self.joined_loops.append(points)
            cell += 1
        self.face = Face(output, self.loops, [(a, b, 0.0) for a, b, _ in self.lines])
        self.fields = output.GetFieldData()

    def field(self, name):
        return self.fields.GetArray(name).GetValue(0)

    def loop_groups(self):
        """How many groups of loops the lines leave: 1 when every hole is reached."""
        parent = {self.loop_of(ids[0]): self.loop_of(ids[0]) for ids in self.loops}

        def find(x):
            while parent[x] != x:
                x = parent[x]
            return x
        for a, b, _ in self.lines:
            la, lb = self.loop_of(a), self.loop_of(b)
            if la >= 0 and lb >= 0:
                parent[find(la)] = find(lb)
        return len({find(x) for x in parent})

    def crossing_lines(self):
        """Pairs of lines that properly cross, one of them a bridge."""
        found = []
        for i, (a, b, kind) in enumerate(self.lines):
            for c, d, other in self.lines[i + 1:]:
                if BRIDGE not in (kind, other) or {a, b} & {c, d}:
                    continue
                p, q, r, s = (self.face.position(x) for x in (a, b, c, d))
                if (cross(sub(q, p), sub(r, p)) * cross(sub(q, p), sub(s, p)) < 0 and
                        cross(sub(s, r), sub(p, r)) * cross(sub(s, r), sub(q, r)) < 0):
                    found.append(((a, b), (c, d)))
        return found


def joined(polydata, element_size):
    return Joined(build_diagram(polydata, element_size).output)


class Pipeline:
    """Stages 1 to 3 on a face, with the joined loop shown; errors are collected."""

    def __init__(self, polydata, element_size, smooth_hole_splits=4):
        self.marker = vtkConcavityMarker()
        self.marker.SetInputData(polydata)
        self.marker.SetElementSize(element_size)
        self.builder = vtkNotchDiagramBuilder()
        self.builder.SetInputConnection(self.marker.GetOutputPort())
        self.builder.SetSmoothHoleSplits(smooth_hole_splits)
        self.builder.SetShowJoinedLoop(True)
        self.partition = vtkVirtualFacePartitioner()
        self.partition.SetInputConnection(self.builder.GetOutputPort())
        self.errors = ErrorLog(self.marker, self.builder, self.partition)
        self.partition.Update()
        self.diagram = Joined(self.builder.GetOutput())


class MultiloopFaces(unittest.TestCase):
    CASES = {
        "plate_circle_hole": lambda: (read("plate_circle_hole"), 5.0),
        "plate_two_slots": lambda: (read("plate_two_slots"), 5.0),
        "plate with a 10 x 10 grid of holes": lambda: (plate_with_hole_grid(10, 10.0, 4.0), 2.0),
        "plate_circle_hole, bridged (SmoothHoleSplits 0)": lambda: (read("plate_circle_hole"), 5.0, 0),
    }

    def test_the_joined_loop_visits_every_loop_and_walks_each_join_there_and_back(self):
        for name, case in self.CASES.items():
            with self.subTest(face=name):
                run = Pipeline(*case())
                self.assertEqual(run.errors.messages, [])
                diagram = run.diagram
                self.assertEqual(len(diagram.joined_loops), 1)
                walk = diagram.joined_loops[0]
                self.assertEqual(walk[0], walk[-1], "the joined loop closes")
                on_loops = {i for loop in diagram.loops for i in loop}
                self.assertEqual(on_loops - set(walk), set(), "every loop's nodes are on it")
                # Each step is a boundary edge or a piece of a joining line, and a joining
                # line it takes is taken both ways: the hole is entered and left by it.
                boundary = {(a, b) for loop in diagram.loops for a, b in zip(loop, loop[1:] + loop[:1])}
                join_steps = {(a, b) for cell in diagram.joining_cells for a, b in zip(cell, cell[1:])}
                join_steps |= {(b, a) for a, b in join_steps}
                steps = list(zip(walk, walk[1:]))
                for step in steps:
                    self.assertTrue(step in boundary or step in join_steps, "step %d-%d" % step)
                taken = [step for step in steps if step not in boundary]
                self.assertEqual(sorted(taken), sorted((b, a) for a, b in taken))
                # Walking a join there and back visits its nodes twice; the outer loop's and
                # holes' own nodes once, but where a detour leaves or arrives.
                holes = len(diagram.loops) - 1
                self.assertEqual(len({frozenset(step) for step in taken}) > 0, holes > 0)
                self.assertEqual(len(walk), len(on_loops) + 1 + len(taken))

    def test_partitions_are_single_loop_virtual_faces_that_pass_the_exact_check(self):
        for name, case in self.CASES.items():
            with self.subTest(face=name):
                run = Pipeline(*case())
                self.assertEqual(run.errors.messages, [])
                self.assertTrue(run.partition.GetVerifyPartition())
                output = run.partition.GetOutput()
                self.assertGreater(output.GetNumberOfPolys(), 0)
                self.assertEqual(output.GetNumberOfCells(), output.GetNumberOfPolys(),
                                 "one polygon cell, a single loop, per virtual face")
                for polygon in polygons(output):
                    # A point repeats only where a part walks a bridge both ways.
                    repeated = [i for i in set(polygon) if polygon.count(i) > 1]
                    bridged = {i for cell in run.diagram.bridge_cells for i in cell}
                    self.assertEqual(set(repeated) - bridged, set())

    def test_every_hole_is_joined_by_lines_that_cross_nothing(self):
        for name, case in self.CASES.items():
            with self.subTest(face=name):
                run = Pipeline(*case())
                self.assertEqual(run.errors.messages, [])
                diagram = run.diagram
                self.assertEqual(diagram.loop_groups(), 1)
                for a, b, kind in diagram.lines:
                    self.assertIsNone(boundary_problem(diagram.face, a, b),
                                      "line %d-%d (EdgeKind %d)" % (a, b, kind))
                self.assertEqual(diagram.crossing_lines(), [])

    def test_circular_hole_gets_four_virtual_reflex_vertices_on_the_axes(self):
        diagram = joined(read("plate_circle_hole"), 5.0)
        kinds = diagram.output.GetPointData().GetArray("VertexKind")
        hole = [diagram.output.GetPoint(i) for i in range(diagram.output.GetNumberOfPoints())
                if kinds.GetValue(i) == VIRTUAL_REFLEX]
        self.assertEqual(len(hole), 4)
        # In (-45, 315], so that 0 degrees sorts first whichever side of it rounding puts it.
        angles = sorted((math.degrees(math.atan2(y - 30.0, x - 50.0)) + 45.0) % 360.0 - 45.0
                        for x, y, _ in hole)
        for angle, expected in zip(angles, (0.0, 90.0, 180.0, 270.0)):
            self.assertAlmostEqual(angle, expected, delta=0.5)
        # On the loop as stage 1 discretized it: within the chords' sag (about 0.1) of the circle.
        for x, y, _ in hole:
            self.assertAlmostEqual(math.hypot(x - 50.0, y - 30.0), 15.0, delta=0.2)
        # Fig. 12: the plate with its hole in four parts.
        self.assertEqual(diagram.field("PartCount"), 4)

    def test_a_small_face_far_from_the_origin_splits_its_hole_alike(self):
        # A millimetre-sized plate 10^5 from the origin: its 2D coordinates are large
        # against its size, where sums of cross products of positions would cancel.
        from vtkmodules.vtkCommonTransforms import vtkTransform
        transform = vtkTransform()
        transform.PostMultiply()
        transform.Scale(1e-3, 1e-3, 1e-3)
        transform.Translate(1e5, -7e4, 0.0)
        run = Pipeline(transformed(read("plate_circle_hole"), transform), 5e-3)
        self.assertEqual(run.errors.messages, [])
        self.assertEqual(run.diagram.field("ReflexCount"), 4)
        self.assertEqual(run.partition.GetOutput().GetNumberOfPolys(), 4)

    def test_a_block_of_bridged_holes_far_from_the_outer_loop_reaches_it(self):
        # A bolt pattern of 3 x 3 holes in the middle of a plate: the first round of bridges
        # joins the holes to each other, and the next must look past the block's own holes,
        # all nearer than the plate's edge (a pitch of 10 against 85).
        run = Pipeline(plate_with_round_hole_block(3, 10.0, 2.0, 200.0), 1.0, smooth_hole_splits=0)
        self.assertEqual(run.errors.messages, [])
        self.assertEqual(run.diagram.field("BridgeCount"), 9)
        self.assertEqual(run.diagram.loop_groups(), 1)
        self.assertEqual(run.diagram.crossing_lines(), [])
        loop_of = run.diagram.loop_of
        to_outer = [ids for ids in run.diagram.bridge_cells if 0 in (loop_of(ids[0]), loop_of(ids[-1]))]
        self.assertEqual(len(to_outer), 1)
        self.assertEqual(run.partition.GetOutput().GetNumberOfPolys(), 1)

    def test_no_split_leaves_smooth_holes_alone(self):
        marker = vtkConcavityMarker()
        marker.SetInputData(read("plate_circle_hole"))
        marker.SetElementSize(5.0)
        builder = vtkNotchDiagramBuilder()
        builder.SetInputConnection(marker.GetOutputPort())
        builder.SetSmoothHoleSplits(0)
        builder.Update()
        diagram = Joined(builder.GetOutput())
        self.assertEqual(diagram.field("ReflexCount"), 0)
        self.assertEqual(diagram.field("BridgeCount"), 1)
        # The bridge is discretized at ElementSize.
        bridge = [cell for cell in diagram.bridge_cells]
        self.assertEqual(len(bridge), 1)
        points = [diagram.output.GetPoint(i) for i in bridge[0]]
        steps = [math.dist(p, q) for p, q in zip(points, points[1:])]
        self.assertGreater(len(steps), 1)
        self.assertLessEqual(max(steps), 5.0 * (1 + 1e-9))
        self.assertEqual(diagram.loop_groups(), 1)
        self.assertEqual(diagram.field("PartCount"), 1)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
