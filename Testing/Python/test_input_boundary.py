# SPDX-License-Identifier: GPL-3.0-or-later
"""What stages 1 to 3 carry of the input boundary for the mesher (docs/DATA_CONTRACT.md):
the point array BoundaryParameter and the field data InputLoopPoints, InputLoopOffsets,
InputLoopLength, InputSegmentTargetSize, InputSegmentEdgeId and InputSegmentFrozenCount.

Stage 1's chords cut across faceted arcs, so its nodes and stage 2's pair vertices lie off
the input; BoundaryParameter must put every one of them back on the input boundary.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import bisect
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog, read
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner

PAIR, VIRTUAL = 4, 3
BOUNDARY_EDGE = 0
FIELD_ARRAYS = ("InputLoopPoints", "InputLoopOffsets", "InputLoopLength", "InputSegmentTargetSize",
                "InputSegmentEdgeId", "InputSegmentFrozenCount")
# Faces with faceted arcs, at the sizes the brief names, and a rectilinear face with holes.
FACES = (("l_fillet", 12.0), ("l_fillet", 1.0), ("bracket_fillet", 4.0), ("plate_circle_hole", 5.0),
         ("plate_two_slots", 5.0))


def run_stages(polydata, element_size, show_candidates=False):
    """The outputs of stages 1, 2 and 3 on the face, and the errors they reported."""
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    diagram = vtkNotchDiagramBuilder()
    diagram.SetInputConnection(marker.GetOutputPort())
    diagram.SetShowCandidates(show_candidates)
    partition = vtkVirtualFacePartitioner()
    partition.SetInputConnection(diagram.GetOutputPort())
    errors = ErrorLog(marker, diagram, partition)
    partition.Update()
    return marker.GetOutput(), diagram.GetOutput(), partition.GetOutput(), errors.messages


def values(array):
    return [array.GetValue(i) for i in range(array.GetNumberOfValues())]


def point_values(output, name):
    return values(output.GetPointData().GetArray(name))


def cells_of(cell_array):
    result, ids = [], vtkIdList()
    cell_array.InitTraversal()
    while cell_array.GetNextCell(ids):
        result.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return result


def loop_cells(output):
    """The loops of a stage-1 or stage-2 output, as point ids without the closing repeat."""
    lines = cells_of(output.GetLines())
    kinds = output.GetCellData().GetArray("EdgeKind")
    first_line = output.GetNumberOfVerts()
    return [ids[:-1] for c, ids in enumerate(lines)
            if kinds is None or kinds.GetValue(first_line + c) == BOUNDARY_EDGE]


def distance(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


class InputBoundary:
    """The field data of an output, read back: each loop's input points and their arclength."""

    def __init__(self, output):
        fields = output.GetFieldData()
        self.arrays = {name: fields.GetAbstractArray(name) for name in FIELD_ARRAYS}
        points = self.arrays["InputLoopPoints"]
        offsets = values(self.arrays["InputLoopOffsets"])
        self.offsets = offsets
        self.loops = [[points.GetTuple3(k) for k in range(offsets[l], offsets[l + 1])]
                      for l in range(len(offsets) - 1)]
        self.arclengths = []
        for loop in self.loops:
            arclength = [0.0]
            for k in range(len(loop)):
                arclength.append(arclength[-1] + distance(loop[k], loop[(k + 1) % len(loop)]))
            self.arclengths.append(arclength)

    def segment_at(self, loop, s):
        """The input segment holding arclength s of the loop."""
        arclength = self.arclengths[loop]
        return min(max(bisect.bisect_right(arclength, s) - 1, 0), len(self.loops[loop]) - 1)

    def point_at(self, loop, s):
        """The input boundary point at arclength s of the loop: the mesher's evaluation."""
        k = self.segment_at(loop, s)
        a, b = self.loops[loop][k], self.loops[loop][(k + 1) % len(self.loops[loop])]
        t = (s - self.arclengths[loop][k]) / (self.arclengths[loop][k + 1] - self.arclengths[loop][k])
        return tuple(a[i] + t * (b[i] - a[i]) for i in range(3))

    def distance_to_input(self, loop, p):
        """How far point p is from the loop's input polyline."""
        pts = self.loops[loop]
        best = math.inf
        for k in range(len(pts)):
            a, b = pts[k], pts[(k + 1) % len(pts)]
            ab = [b[i] - a[i] for i in range(3)]
            t = sum((p[i] - a[i]) * ab[i] for i in range(3)) / sum(x * x for x in ab)
            t = min(max(t, 0.0), 1.0)
            best = min(best, distance(p, [a[i] + t * ab[i] for i in range(3)]))
        return best


def polyline_face(sides, cell_arrays=None, vertex_cell=False):
    """A polydata whose boundary is given as open polylines, one per entry of `sides` (lists of
    (x, y) points in the plane z = 0), with cell arrays {name: one value per side}. With
    `vertex_cell`, a vertex cell comes first, so that the sides' cell ids start at 1."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    lines = vtkCellArray()
    for side in sides:
        ids = [points.InsertNextPoint(x, y, 0.0) for x, y in side]
        lines.InsertNextCell(len(ids), ids)
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.SetLines(lines)
    if vertex_cell:
        verts = vtkCellArray()
        verts.InsertNextCell(1, [0])
        polydata.SetVerts(verts)
    for name, per_side in (cell_arrays or {}).items():
        array = vtkDoubleArray()
        array.SetName(name)
        for value in ([0.0] if vertex_cell else []) + list(per_side):
            array.InsertNextValue(value)
        polydata.GetCellData().AddArray(array)
    return polydata


def closed_face(points, cell_arrays=None):
    """One closed polyline through the (x, y) points (a single input cell)."""
    return polyline_face([list(points) + [points[0]]], cell_arrays)


def rounded_l(radius=30.0, facets=48):
    """An L whose outer corner, opposite the reflex corner, is a faceted arc: the reflex
    corner's split line ends on a stage-1 chord of the arc, off the input. (With 24 facets,
    which turn by 3.75 degrees, a chord across a facet's end at ElementSize 2 or 4 lies 0.011
    ElementSize off the input.)"""
    arc = [(radius - radius * math.sin(0.5 * math.pi * k / facets),
            radius - radius * math.cos(0.5 * math.pi * k / facets)) for k in range(facets + 1)]
    return closed_face([(radius, 0.0), (60.0, 0.0), (60.0, 20.0), (20.0, 20.0), (20.0, 60.0),
                        (0.0, 60.0)] + arc[::-1][:-1])


def signed_area(points):
    """Of a loop in the plane z = 0: positive when counter-clockwise."""
    return 0.5 * sum(points[k][0] * points[(k + 1) % len(points)][1] -
                     points[(k + 1) % len(points)][0] * points[k][1] for k in range(len(points)))


def plate_with_round_hole(start_degrees=-5.0, facets=48):
    """A plate with a faceted circular hole whose input starts a little below the +x axis:
    the ray stage 2 splits the hole with along +x meets the chord that closes its loop."""
    outer = [(0.0, 0.0), (100.0, 0.0), (100.0, 60.0), (0.0, 60.0)]
    hole = [(50.0 + 15.0 * math.cos(math.radians(start_degrees + 360.0 * k / facets)),
             30.0 + 15.0 * math.sin(math.radians(start_degrees + 360.0 * k / facets))) for k in range(facets)]
    return polyline_face([outer + outer[:1], hole + hole[:1]])


class Checks(unittest.TestCase):
    def check_field_data(self, output, reference, input_points, stage):
        """The field arrays: present, of the contract's types and consistent sizes; stage 1's
        loops start at their first node and hold every input point."""
        boundary = InputBoundary(output)
        arrays = boundary.arrays
        for name in FIELD_ARRAYS:
            self.assertIsNotNone(arrays[name], f"stage {stage} has no {name}")
        self.assertEqual(arrays["InputLoopPoints"].GetNumberOfComponents(), 3)
        for name in ("InputLoopPoints", "InputLoopLength", "InputSegmentTargetSize"):
            self.assertIsInstance(arrays[name], vtkDoubleArray, name)
        for name in ("InputLoopOffsets", "InputSegmentEdgeId", "InputSegmentFrozenCount"):
            self.assertIsInstance(arrays[name], vtkIdTypeArray, name)
        offsets = boundary.offsets
        loop_count = len(set(point_values(reference, "LoopId")))
        self.assertEqual(len(offsets), loop_count + 1)
        self.assertEqual(offsets[0], 0)
        self.assertTrue(all(a < b for a, b in zip(offsets, offsets[1:])))
        segments = offsets[-1]
        for name in ("InputLoopPoints", "InputSegmentTargetSize", "InputSegmentEdgeId",
                     "InputSegmentFrozenCount"):
            self.assertEqual(arrays[name].GetNumberOfTuples(), segments, name)
        lengths = values(arrays["InputLoopLength"])
        self.assertEqual(len(lengths), loop_count)
        for l in range(loop_count):
            self.assertAlmostEqual(lengths[l], boundary.arclengths[l][-1], delta=1e-12 * lengths[l])
        # Every input point, once.
        flattened = sorted(p for loop in boundary.loops for p in loop)
        self.assertEqual(flattened, sorted(set(input_points)))
        # Stages 2 and 3 pass stage 1's arrays on unchanged.
        if output is not reference:
            for name in FIELD_ARRAYS:
                expected = reference.GetFieldData().GetAbstractArray(name)
                self.assertEqual([arrays[name].GetTuple(k) for k in range(arrays[name].GetNumberOfTuples())],
                                 [expected.GetTuple(k) for k in range(expected.GetNumberOfTuples())], name)
        return boundary

    def check_loops(self, output, boundary, stage_one_nodes, element_size):
        """Along each loop: BoundaryParameter starts at 0 and increases below the loop's
        length; stage-1 nodes (`stage_one_nodes`: their points by LoopId) evaluate back to
        themselves, points stage 2 inserts on the chords to within reach."""
        parameters = point_values(output, "BoundaryParameter")
        loop_ids = point_values(output, "LoopId")
        kinds = point_values(output, "VertexKind")
        lengths = values(boundary.arrays["InputLoopLength"])
        size = output.GetLength()
        on_loops = set()
        for ids in loop_cells(output):
            loop = loop_ids[ids[0]]
            along = [parameters[i] for i in ids]
            self.assertEqual(along[0], 0.0)
            self.assertTrue(all(a < b for a, b in zip(along, along[1:])), f"loop {loop}: {along}")
            self.assertLess(along[-1], lengths[loop])
            for i in ids:
                on_loops.add(i)
                p = output.GetPoint(i)
                error = distance(boundary.point_at(loop, parameters[i]), p)
                # Stage 2 maps the nodes to the face's plane and back: the same within rounding.
                if min(distance(p, q) for q in stage_one_nodes[loop]) <= 1e-12 * size:
                    self.assertLessEqual(error, 1e-9 * size, f"node {i} of loop {loop}")
                elif kinds[i] == PAIR:
                    self.assertLessEqual(error, 0.01 * element_size, f"pair vertex {i} of loop {loop}")
                else:
                    # A smooth hole's split point (stage 2), on a chord of a coarse circle.
                    self.assertEqual(kinds[i], VIRTUAL)
                    self.assertLessEqual(error, 0.05 * element_size, f"split point {i} of loop {loop}")
        for i in range(output.GetNumberOfPoints()):
            if i not in on_loops:
                self.assertEqual(parameters[i], -1.0, f"point {i} is on no loop")

    def check_stages(self, polydata, element_size, show_candidates=False):
        marked, diagram, partition, errors = run_stages(polydata, element_size, show_candidates)
        self.assertEqual(errors, [])
        input_points = [polydata.GetPoint(i) for i in range(polydata.GetNumberOfPoints())]
        stage_one_nodes = {}
        for i in range(marked.GetNumberOfPoints()):
            stage_one_nodes.setdefault(point_values(marked, "LoopId")[i], []).append(marked.GetPoint(i))
        boundary = self.check_field_data(marked, marked, input_points, 1)
        # Each loop's input points start at the input point its first node is.
        for ids in loop_cells(marked):
            loop = point_values(marked, "LoopId")[ids[0]]
            self.assertEqual(boundary.loops[loop][0], marked.GetPoint(ids[0]))
        self.check_loops(marked, boundary, stage_one_nodes, element_size)
        boundary = self.check_field_data(diagram, marked, input_points, 2)
        self.check_loops(diagram, boundary, stage_one_nodes, element_size)
        # Stage 3 keeps stage 2's points and their parameters; its interior vertices get -1.
        self.check_field_data(partition, marked, input_points, 3)
        parameters = point_values(partition, "BoundaryParameter")
        diagram_count = diagram.GetNumberOfPoints()
        self.assertEqual(parameters[:diagram_count], point_values(diagram, "BoundaryParameter"))
        self.assertTrue(all(p == -1.0 for p in parameters[diagram_count:]))
        return marked, diagram, partition


class Parameters(Checks):
    def test_bundled_faces(self):
        for name, element_size in FACES:
            with self.subTest(face=name, element_size=element_size):
                self.check_stages(read(name), element_size)

    def test_split_point_on_the_chord_that_closes_a_loop(self):
        # There BoundaryParameter wraps round to the loop's length.
        diagram = self.check_stages(plate_with_round_hole(), 5.0)[1]
        kinds = point_values(diagram, "VertexKind")
        hole = [ids for ids in loop_cells(diagram) if point_values(diagram, "LoopId")[ids[0]] == 1][0]
        self.assertEqual(kinds[hole[-1]], VIRTUAL)

    def test_stage_one_nodes_lie_off_their_chords_on_arcs(self):
        # The point of BoundaryParameter: on the faceted arcs, stage 1 drops input points, so
        # the boundary the nodes outline is not the input's.
        marked = run_stages(read("plate_circle_hole"), 5.0)[0]
        boundary = InputBoundary(marked)
        hole = [ids for ids in loop_cells(marked) if point_values(marked, "LoopId")[ids[0]] == 1][0]
        self.assertLess(len(hole), len(boundary.loops[1]))
        middle = [0.5 * (a + b) for a, b in zip(marked.GetPoint(hole[0]), marked.GetPoint(hole[1]))]
        self.assertGreater(boundary.distance_to_input(1, middle), 0.01 * 5.0)

    def test_pair_vertices_on_arc_chords(self):
        # The reflex corner's lines end on the arc's chords: off the input, but their
        # parameters put them back within 0.01 ElementSize.
        face = rounded_l()
        for element_size in (2.0, 3.0, 4.0):
            with self.subTest(element_size=element_size):
                diagram = self.check_stages(face, element_size)[1]
                boundary = InputBoundary(diagram)
                kinds = point_values(diagram, "VertexKind")
                off_input = [boundary.distance_to_input(0, diagram.GetPoint(i))
                             for i in range(diagram.GetNumberOfPoints()) if kinds[i] == PAIR]
                self.assertTrue(off_input and max(off_input) > 1e-4 * element_size, off_input)

    def test_points_off_the_loops_get_minus_one(self):
        # Candidate ends (stage 2) and, in the multiloop faces, bridge points.
        self.check_stages(read("plate_two_slots"), 5.0, show_candidates=True)
        self.check_stages(read("l_fillet"), 12.0, show_candidates=True)

    def test_holes_run_against_their_outer_loop(self):
        # A hole given in its outer loop's direction is turned round by stage 1: its input
        # points follow, from the input point of its first node.
        outer = [(0.0, 0.0), (40.0, 0.0), (40.0, 40.0), (0.0, 40.0)]
        hole = [(10.0, 10.0), (30.0, 10.0), (30.0, 30.0), (10.0, 30.0)]
        for name, given in (("same way", hole), ("other way", hole[::-1])):
            with self.subTest(hole=name):
                face = polyline_face([outer + outer[:1], given + given[:1]])
                boundary = InputBoundary(self.check_stages(face, 5.0)[0])
                self.assertGreater(signed_area(boundary.loops[0]), 0.0)
                self.assertLess(signed_area(boundary.loops[1]), 0.0)


SQUARE_SIDES = (  # one open polyline per side; the bottom has two segments, the top runs backwards
    [(0.0, 0.0), (4.0, 0.0), (10.0, 0.0)],
    [(10.0, 0.0), (10.0, 10.0)],
    [(0.0, 10.0), (10.0, 10.0)],
    [(0.0, 10.0), (0.0, 0.0)],
)
SQUARE_TARGET_SIZES = (1.5, 0.0, 2.5, 3.5)
SQUARE_FROZEN_COUNTS = (4, 0, 0, 7)


def side_of(a, b):
    """Which of SQUARE_SIDES the segment from a to b lies on."""
    if a[1] == b[1] == 0.0:
        return 0
    if a[0] == b[0] == 10.0:
        return 1
    if a[1] == b[1] == 10.0:
        return 2
    return 3


class SegmentControls(Checks):
    def check_square(self, sides, order, around=None):
        """The square of `sides` (SQUARE_SIDES in `order`), a hole in the closed loop `around`
        if given: every segment gets its side's cell, TargetSize and FrozenCount."""
        frame = [list(around) + [around[0]]] if around else []
        face = polyline_face(frame + list(sides),
                             {"TargetSize": [0.0] * len(frame) + [SQUARE_TARGET_SIZES[s] for s in order],
                              "FrozenCount": [0] * len(frame) + [SQUARE_FROZEN_COUNTS[s] for s in order]},
                             vertex_cell=True)
        marked, diagram, partition = self.check_stages(face, 1.0)
        square = len(frame)  # its LoopId: the joined loops come after the closed ones
        for output in (marked, diagram, partition):
            boundary = InputBoundary(output)
            points = boundary.loops[square]
            self.assertEqual(len(points), 5)
            first = boundary.offsets[square]
            edge_ids = values(boundary.arrays["InputSegmentEdgeId"])[first:]
            target_sizes = values(boundary.arrays["InputSegmentTargetSize"])[first:]
            frozen_counts = values(boundary.arrays["InputSegmentFrozenCount"])[first:]
            for k in range(5):
                side = side_of(points[k], points[(k + 1) % 5])
                # Cell 0 is the vertex cell, then the frame, then the sides in `order`.
                self.assertEqual(edge_ids[k], 1 + len(frame) + order.index(side), f"segment {k}")
                self.assertEqual(target_sizes[k], SQUARE_TARGET_SIZES[side], f"segment {k}")
                self.assertEqual(frozen_counts[k], SQUARE_FROZEN_COUNTS[side], f"segment {k}")
        # The square's loop cell joins four input cells: its TargetSize and FrozenCount are -1.
        cells = marked.GetCellData()
        loop_cell = marked.GetNumberOfVerts() + [
            point_values(marked, "LoopId")[ids[0]] for ids in loop_cells(marked)].index(square)
        self.assertEqual(cells.GetArray("TargetSize").GetValue(loop_cell), -1.0)
        self.assertEqual(cells.GetArray("FrozenCount").GetValue(loop_cell), -1)
        return InputBoundary(marked).loops[square]

    def test_square_of_four_polylines(self):
        points = self.check_square(SQUARE_SIDES, [0, 1, 2, 3])
        self.assertGreater(signed_area(points), 0.0)

    def test_square_of_four_polylines_in_another_order(self):
        # The sides from the left one, all but the top backwards: the loop is joined clockwise
        # in the xy-plane, and keeps that direction (an outer loop defines the face normal).
        sides = [SQUARE_SIDES[3][::-1], SQUARE_SIDES[2], SQUARE_SIDES[1][::-1], SQUARE_SIDES[0][::-1]]
        points = self.check_square(sides, [3, 2, 1, 0])
        self.assertLess(signed_area(points), 0.0)

    def test_square_hole_of_four_polylines(self):
        # As a hole of a counter-clockwise frame: given counter-clockwise, stage 1 turns it round.
        frame = [(-10.0, -10.0), (20.0, -10.0), (20.0, 20.0), (-10.0, 20.0)]
        for name, sides, order in (("counter-clockwise", SQUARE_SIDES, [0, 1, 2, 3]),
                                   ("clockwise", [SQUARE_SIDES[3][::-1], SQUARE_SIDES[2], SQUARE_SIDES[1][::-1],
                                                  SQUARE_SIDES[0][::-1]], [3, 2, 1, 0])):
            with self.subTest(given=name):
                points = self.check_square(sides, order, around=frame)
                self.assertLess(signed_area(points), 0.0)

    def test_one_cell_loop(self):
        face = closed_face([(0.0, 0.0), (60.0, 0.0), (60.0, 20.0), (20.0, 20.0), (20.0, 60.0), (0.0, 60.0)],
                           {"TargetSize": [2.0], "FrozenCount": [9]})
        marked = self.check_stages(face, 5.0)[0]
        boundary = InputBoundary(marked)
        self.assertEqual(values(boundary.arrays["InputSegmentTargetSize"]), [2.0] * 6)
        self.assertEqual(values(boundary.arrays["InputSegmentFrozenCount"]), [9] * 6)
        self.assertEqual(values(boundary.arrays["InputSegmentEdgeId"]), [0] * 6)
        loop_cell = marked.GetNumberOfVerts()
        self.assertEqual(marked.GetCellData().GetArray("TargetSize").GetValue(loop_cell), 2.0)
        self.assertEqual(marked.GetCellData().GetArray("FrozenCount").GetValue(loop_cell), 9)
        self.assertEqual(marked.GetCellData().GetArray("FrozenCount").GetValue(0), 0)  # a vertex cell

    def test_without_the_cell_arrays(self):
        marked = self.check_stages(read("l_shape"), 5.0)[0]
        boundary = InputBoundary(marked)
        self.assertEqual(set(values(boundary.arrays["InputSegmentTargetSize"])), {0.0})
        self.assertEqual(set(values(boundary.arrays["InputSegmentFrozenCount"])), {0})
        self.assertIsNone(marked.GetCellData().GetArray("TargetSize"))


L_CORNERS = [(0.0, 0.0), (60.0, 0.0), (60.0, 20.0), (20.0, 20.0), (20.0, 60.0), (0.0, 60.0)]


def l_sides():
    """The L as six open polylines, one per side: cell c is the side from corner c."""
    return [[L_CORNERS[c], L_CORNERS[(c + 1) % 6]] for c in range(6)]


class FrozenCountFreezes(Checks):
    def pair_vertex_cells(self, diagram):
        """The input cells the pair vertices lie on."""
        boundary = InputBoundary(diagram)
        parameters = point_values(diagram, "BoundaryParameter")
        kinds = point_values(diagram, "VertexKind")
        loop_ids = point_values(diagram, "LoopId")
        edge_ids = values(boundary.arrays["InputSegmentEdgeId"])
        return {edge_ids[boundary.offsets[loop_ids[i]] + boundary.segment_at(loop_ids[i], parameters[i])]
                for i in range(diagram.GetNumberOfPoints()) if kinds[i] == PAIR}

    def test_no_pair_vertex_on_a_cell_with_a_frozen_count(self):
        free = self.check_stages(polyline_face(l_sides()), 5.0)[1]
        cells = self.pair_vertex_cells(free)
        self.assertEqual(len(cells), 1)
        frozen_cell = cells.pop()
        counts = [3 if c == frozen_cell else 0 for c in range(6)]
        diagram = self.check_stages(polyline_face(l_sides(), {"FrozenCount": counts}), 5.0)[1]
        self.assertEqual(diagram.GetFieldData().GetArray("SplitLineCount").GetValue(0), 1)
        self.assertNotIn(frozen_cell, self.pair_vertex_cells(diagram))
        # A FrozenCount of 0 freezes nothing.
        same = self.check_stages(polyline_face(l_sides(), {"FrozenCount": [0] * 6}), 5.0)[1]
        self.assertEqual(self.pair_vertex_cells(same), {frozen_cell})


class BadControls(unittest.TestCase):
    def run_marker(self, polydata):
        marker = vtkConcavityMarker()
        marker.SetInputData(polydata)
        marker.SetElementSize(1.0)
        errors = ErrorLog(marker)
        marker.Update()
        return marker.GetOutput(), errors.messages

    def test_bad_values_name_the_cell(self):
        good = [0.0, 0.0, 0.0, 0.0]
        for name, bad in (("TargetSize", -1.0), ("TargetSize", math.nan), ("TargetSize", math.inf),
                          ("FrozenCount", -2.0), ("FrozenCount", 2.5), ("FrozenCount", math.nan)):
            with self.subTest(name=name, value=bad):
                values_per_side = list(good)
                values_per_side[2] = bad
                face = polyline_face(SQUARE_SIDES, {name: values_per_side}, vertex_cell=True)
                output, errors = self.run_marker(face)
                self.assertEqual(len(errors), 1, errors)
                self.assertIn("input cell 3", errors[0])
                self.assertIn(name, errors[0])
                self.assertEqual(output.GetNumberOfPoints(), 0)

    def test_parameters_without_the_field_data(self):
        marker = vtkConcavityMarker()
        marker.SetInputData(read("l_shape"))
        marker.SetElementSize(5.0)
        marker.Update()
        spoiled = vtkPolyData()
        spoiled.DeepCopy(marker.GetOutput())
        spoiled.GetFieldData().RemoveArray("InputLoopOffsets")
        diagram = vtkNotchDiagramBuilder()
        diagram.SetInputData(spoiled)
        errors = ErrorLog(diagram)
        diagram.Update()
        self.assertEqual(len(errors.messages), 1, errors.messages)
        self.assertIn("InputLoopOffsets", errors.messages[0])


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
