# SPDX-License-Identifier: GPL-3.0-or-later
"""vtkNotchDiagramBuilder (stage 2) on every bundled face, through the Python-wrapped module.

Checks the split lines of the notch diagram (paper 5.3, 5.4) geometrically: they start at
every reflex vertex, stay inside their face, leave no reflex angle behind, do not run side by
side as slivers, do not depend on the face's placement, and cut the face into no more parts
than the dent diagram (paper 4.2).

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import functools
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform

from agstest import FACES, ErrorLog, read, transformed
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapTFIMesher, vtkVirtualFacePartitioner

ELEMENT_SIZE = {face["name"]: face["element_size"] for face in FACES}
ORTHOGONAL_FACES = ("l_shape", "t_shape", "u_shape", "plus", "h_shape", "staircase_5", "ortho_mixed",
                    "comb_6", "skyline_200", "plate_two_slots", "real_rooms_star_cgal")
REFLEX_KINDS = (2, 3)  # VertexKind: reflex corner, virtual reflex vertex
BOUNDARY_EDGE, SPLIT_LINE = 0, 1  # EdgeKind
NOTCH, DENT = 0, 1
RELATIVE_TOLERANCE = 1e-9  # of the face's size, for "on the boundary"
PLACEMENT_TOLERANCE = 1e-6  # of the face's size, for end points of a moved copy
SIDE_BY_SIDE_DEGREES = 10.0


# ---- Running the filters -------------------------------------------------------------------


class FilterError(AssertionError):
    pass


def build_diagram(polydata, element_size, diagram_type=NOTCH, show_candidates=False):
    """Stages 1 and 2 on a face; an error of either fails the test with its message."""
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    builder = vtkNotchDiagramBuilder()
    builder.SetInputConnection(marker.GetOutputPort())
    builder.SetDiagramType(diagram_type)
    builder.SetShowCandidates(show_candidates)
    errors = ErrorLog(marker, builder)
    builder.Update()
    if errors.messages:
        raise FilterError("; ".join(errors.messages))
    return Diagram(builder.GetOutput())


@functools.lru_cache(maxsize=None)
def face_diagram(name, diagram_type=NOTCH):
    return build_diagram(read(name), ELEMENT_SIZE[name], diagram_type)


def closed_polyline(points):
    """A polydata with one closed polyline through the (x, y) points, in the plane z = 0."""
    vtk_points = vtkPoints()
    for x, y in points:
        vtk_points.InsertNextPoint(x, y, 0.0)
    lines = vtkCellArray()
    ids = list(range(len(points))) + [0]
    lines.InsertNextCell(len(ids), ids)
    polydata = vtkPolyData()
    polydata.SetPoints(vtk_points)
    polydata.SetLines(lines)
    return polydata


def staircase(steps, rise):
    """An orthogonal staircase of `steps` steps: steps - 1 reflex vertices, no two of them on a
    common horizontal or vertical line (no mirrored pairs)."""
    top = steps * rise
    points = [(0.0, 0.0), (top, 0.0)]
    for k in range(steps):
        points += [(top - k * rise, (k + 1) * rise), (top - (k + 1) * rise, (k + 1) * rise)]
    return closed_polyline(points)


# ---- 2D geometry ---------------------------------------------------------------------------

def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def length(a):
    return math.hypot(a[0], a[1])


def ccw_degrees(start, stop):
    """Angle swept counter-clockwise from direction `start` to `stop`, in [0, 360)."""
    return math.degrees(math.atan2(cross(start, stop), dot(start, stop))) % 360.0


def acute_degrees(u, v):
    """Angle between the lines of two directions, in [0, 90]."""
    return math.degrees(math.atan2(abs(cross(u, v)), abs(dot(u, v))))


def distance_to_segment(p, a, b):
    ab = sub(b, a)
    t = max(0.0, min(1.0, dot(sub(p, a), ab) / dot(ab, ab)))
    return length(sub(p, (a[0] + t * ab[0], a[1] + t * ab[1])))


def segment_distance(a, b, c, d):
    """Distance between the non-crossing segments [a, b] and [c, d]."""
    return min(distance_to_segment(a, c, d), distance_to_segment(b, c, d),
               distance_to_segment(c, a, b), distance_to_segment(d, a, b))


def inside_even_odd(p, loops):
    inside = False
    for loop in loops:
        for a, b in zip(loop, loop[1:] + loop[:1]):
            if (a[1] > p[1]) != (b[1] > p[1]):
                x = a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1])
                if x > p[0]:
                    inside = not inside
    return inside


def vector3(a, b):
    return [b[k] - a[k] for k in range(3)]


def newell_normal(points):
    n = [0.0, 0.0, 0.0]
    for p, q in zip(points, points[1:] + points[:1]):
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return n


def normalized(v):
    size = math.sqrt(sum(c * c for c in v))
    return [c / size for c in v]


def cross3(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


# ---- Reading the output --------------------------------------------------------------------

class Face:
    """One face of the output in its own 2D frame: the outer loop counter-clockwise."""

    def __init__(self, polydata, loops, split_lines):
        self.loops = loops  # point ids per loop, the closing point not repeated
        self.split_lines = split_lines  # (start id, end id, W)
        outer = max(loops, key=lambda ids: math.sqrt(sum(
            c * c for c in newell_normal([polydata.GetPoint(i) for i in ids]))))
        normal = normalized(newell_normal([polydata.GetPoint(i) for i in outer]))
        origin = polydata.GetPoint(outer[0])
        helper = [1.0, 0.0, 0.0] if abs(normal[0]) < 0.9 else [0.0, 1.0, 0.0]
        u = normalized(cross3(helper, normal))
        v = cross3(normal, u)
        self.points = {}
        for ids in loops:
            for i in ids:
                d = vector3(origin, polydata.GetPoint(i))
                self.points[i] = (sum(d[k] * u[k] for k in range(3)), sum(d[k] * v[k] for k in range(3)))
        self.neighbours = {}  # point id: (previous, next) along its loop
        for ids in loops:
            for k, i in enumerate(ids):
                self.neighbours[i] = (ids[k - 1], ids[(k + 1) % len(ids)])
        xs = [p[0] for p in self.points.values()]
        ys = [p[1] for p in self.points.values()]
        self.size = math.hypot(max(xs) - min(xs), max(ys) - min(ys))

    def position(self, point_id):
        return self.points[point_id]

    def loop_positions(self):
        return [[self.points[i] for i in ids] for ids in self.loops]

    def boundary_segments(self):
        for ids in self.loops:
            for a, b in zip(ids, ids[1:] + ids[:1]):
                yield self.points[a], self.points[b]

    def angles_left_at(self, point_id):
        """The angles between consecutive boundary edges and split lines at a split line end,
        on the face side, from the next boundary edge round to the previous one."""
        previous, following = self.neighbours[point_id]
        here = self.points[point_id]
        to_next = sub(self.points[following], here)
        interior = ccw_degrees(to_next, sub(self.points[previous], here))
        directions = []
        for start, end, _ in self.split_lines:
            if point_id in (start, end):
                other = end if start == point_id else start
                directions.append(ccw_degrees(to_next, sub(self.points[other], here)))
        bounds = [0.0] + sorted(directions) + [interior]
        return [b - a for a, b in zip(bounds, bounds[1:])]


class Diagram:
    def __init__(self, output):
        self.output = output
        fields = output.GetFieldData()
        self.element_size = fields.GetArray("ElementSize").GetValue(0)
        self.angle_tolerance = fields.GetArray("AngleTolerance").GetValue(0)
        self.part_count = fields.GetArray("PartCount").GetValue(0)
        kind_array = output.GetPointData().GetArray("VertexKind")
        self.kinds = [kind_array.GetValue(i) for i in range(kind_array.GetNumberOfTuples())]
        edge_kind = output.GetCellData().GetArray("EdgeKind")
        factor = output.GetCellData().GetArray("SplitLineFactor")
        face_id = output.GetCellData().GetArray("FaceId")
        loops, split_lines = {}, {}
        cells = output.GetLines()
        cells.InitTraversal()
        ids = vtkIdList()
        cell_id = output.GetNumberOfVerts()  # cell data lists the vertex cells first
        while cells.GetNextCell(ids):
            points = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
            face = face_id.GetValue(cell_id)
            if edge_kind.GetValue(cell_id) == BOUNDARY_EDGE:
                loops.setdefault(face, []).append(points[:-1])
            elif edge_kind.GetValue(cell_id) == SPLIT_LINE:
                split_lines.setdefault(face, []).append((points[0], points[-1], factor.GetValue(cell_id)))
            cell_id += 1
        self.faces = [Face(output, loops[f], split_lines.get(f, [])) for f in sorted(loops)]

    def split_lines(self):
        """(face, start id, end id, W) of every split line."""
        return [(face, a, b, w) for face in self.faces for a, b, w in face.split_lines]

    def split_line_count(self):
        return len(self.split_lines())

    def reflex_ids(self):
        return [i for i, kind in enumerate(self.kinds) if kind in REFLEX_KINDS]

    def end_points(self):
        """The split lines as pairs of 3D end points."""
        point = self.output.GetPoint
        return [(point(a), point(b)) for _, a, b, _ in self.split_lines()]

    def describe(self, start, end, factor):
        """A split line for failure messages: its end points in space and its W."""
        a, b = self.output.GetPoint(start), self.output.GetPoint(end)
        return "(%g, %g, %g)-(%g, %g, %g) W=%.6g" % (a + b + (factor,))


# ---- Checks shared by the tests ------------------------------------------------------------

def boundary_problem(face, start, end):
    """Why the split line [start, end] leaves its face or crosses or touches the boundary
    anywhere but at its two ends; None when it does not."""
    a, b = face.position(start), face.position(end)
    eps = RELATIVE_TOLERANCE * face.size
    direction = sub(b, a)
    span = length(direction)
    middle = (0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]))
    for c, d in face.boundary_segments():
        side_c = cross(direction, sub(c, a)) / span
        side_d = cross(direction, sub(d, a)) / span
        edge = sub(d, c)
        side_a = cross(edge, sub(a, c)) / length(edge)
        side_b = cross(edge, sub(b, c)) / length(edge)
        if (side_c * side_d < 0 and min(abs(side_c), abs(side_d)) > eps and side_a * side_b < 0 and
                min(abs(side_a), abs(side_b)) > eps):
            return "crosses the boundary segment %s-%s" % (c, d)
        for p in (c, d):
            if length(sub(p, a)) > eps and length(sub(p, b)) > eps and distance_to_segment(p, a, b) <= eps:
                return "touches the boundary at %s" % (p,)
        if distance_to_segment(middle, c, d) <= eps:
            return "runs along the boundary segment %s-%s" % (c, d)
    if not inside_even_odd(middle, face.loop_positions()):
        return "has its midpoint outside the face"
    return None


def side_by_side(face, first, second, element_size):
    """Whether two split lines closer than element_size / 2 run side by side: within 10 degrees
    of parallel and overlapping along their length by more than element_size / 2."""
    a, b = face.position(first[0]), face.position(first[1])
    c, d = face.position(second[0]), face.position(second[1])
    if acute_degrees(sub(b, a), sub(d, c)) > SIDE_BY_SIDE_DEGREES:
        return False
    if length(sub(b, a)) < length(sub(d, c)):
        a, b, c, d = c, d, a, b
    axis = sub(b, a)
    unit = (axis[0] / length(axis), axis[1] / length(axis))
    along_c, along_d = dot(sub(c, a), unit), dot(sub(d, a), unit)
    low, high = max(0.0, min(along_c, along_d)), min(length(axis), max(along_c, along_d))
    if high - low <= 0.5 * element_size:
        return False

    # The two lines over their common stretch, measured along the longer one.
    def on_longer(s):
        return (a[0] + s * unit[0], a[1] + s * unit[1])

    def on_shorter(s):
        t = (s - along_c) / (along_d - along_c)
        return (c[0] + t * (d[0] - c[0]), c[1] + t * (d[1] - c[1]))
    gap = segment_distance(on_longer(low), on_longer(high), on_shorter(low), on_shorter(high))
    return gap < 0.5 * element_size


def same_lines(test, reference, moved, transform, tolerance):
    """Asserts that `moved` has the split lines of `reference` taken through `transform`;
    a failure lists the lines that differ in the reference face's coordinates."""
    back = transform.GetInverse()

    def in_reference(line):
        return tuple(tuple(round(c, 6) for c in back.TransformPoint(p)) for p in line)

    def close(p, q):
        return math.dist(p, q) <= tolerance

    def same(line, other):
        return (close(line[0], other[0]) and close(line[1], other[1])) or \
            (close(line[0], other[1]) and close(line[1], other[0]))

    expected = [(transform.TransformPoint(p), transform.TransformPoint(q)) for p, q in reference]
    unmatched = list(moved)
    missing = []
    for line in expected:
        match = next((other for other in unmatched if same(line, other)), None)
        if match is None:
            missing.append(line)
        else:
            unmatched.remove(match)
    if missing or unmatched:
        test.fail("the diagram lacks the split lines %s and has %s instead (in the reference face's "
                  "coordinates)" % ([in_reference(line) for line in missing],
                                    [in_reference(line) for line in unmatched]))


# ---- Tests ---------------------------------------------------------------------------------

class PaperCases(unittest.TestCase):
    def test_l_shape_has_exactly_one_split_line(self):
        self.assertEqual(face_diagram("l_shape").split_line_count(), 1)

    def test_t_shape_one_split_line_serves_both_reflex_vertices(self):
        diagram = face_diagram("t_shape")
        self.assertEqual(len(diagram.reflex_ids()), 2)
        self.assertEqual(diagram.split_line_count(), 1)
        _, start, end, _ = diagram.split_lines()[0]
        self.assertEqual(sorted((start, end)), sorted(diagram.reflex_ids()))

    def test_near_mirror_one_line_joins_the_two_reflex_vertices(self):
        diagram = face_diagram("near_mirror")
        self.assertEqual(len(diagram.reflex_ids()), 2)
        self.assertEqual(diagram.split_line_count(), 1)
        _, start, end, _ = diagram.split_lines()[0]
        self.assertEqual(sorted((start, end)), sorted(diagram.reflex_ids()))


class EveryFace(unittest.TestCase):
    """The notch diagram of every face in faces.json at its element size."""

    def for_each_face(self, check, diagram_type=NOTCH):
        for face in FACES:
            with self.subTest(face=face["name"]):
                check(face_diagram(face["name"], diagram_type))

    def test_every_reflex_vertex_ends_a_split_line(self):
        def check(diagram):
            ends = {i for _, a, b, _ in diagram.split_lines() for i in (a, b)}
            for reflex in diagram.reflex_ids():
                self.assertIn(reflex, ends, "reflex vertex %s ends no split line" %
                              (diagram.output.GetPoint(reflex),))
        self.for_each_face(check)

    def test_split_lines_stay_inside_the_face_and_cross_no_boundary(self):
        def check(diagram):
            for face, start, end, factor in diagram.split_lines():
                problem = boundary_problem(face, start, end)
                self.assertIsNone(problem, "split line %s %s" % (
                    diagram.describe(start, end, factor), problem))
        self.for_each_face(check)

    def check_angles_left(self, diagram, largest):
        for face, start, end, factor in diagram.split_lines():
            for vertex in (start, end):
                if diagram.kinds[vertex] not in REFLEX_KINDS:
                    continue
                for angle in face.angles_left_at(vertex):
                    self.assertGreater(angle, 0.0, "split line %s leaves its face at %s" % (
                        diagram.describe(start, end, factor), diagram.output.GetPoint(vertex)))
                    self.assertLessEqual(angle, largest, "split line %s leaves an angle of %.6g at %s" % (
                        diagram.describe(start, end, factor), angle, diagram.output.GetPoint(vertex)))

    def test_angles_left_at_reflex_vertices_are_not_reflex(self):
        # 270 - AngleTolerance: no angle left that eqn (3) would call reflex.
        self.for_each_face(lambda diagram: self.check_angles_left(
            diagram, 270.0 - diagram.angle_tolerance + 1e-9))

    def test_angles_left_on_orthogonal_faces_are_at_most_180_degrees(self):
        for name in ORTHOGONAL_FACES:
            with self.subTest(face=name):
                self.check_angles_left(face_diagram(name), 180.0 + 1e-6)

    def test_no_two_split_lines_run_side_by_side(self):
        def check(diagram):
            for face in diagram.faces:
                for i, first in enumerate(face.split_lines):
                    for second in face.split_lines[i + 1:]:
                        self.assertFalse(side_by_side(face, first, second, diagram.element_size),
                                         "split lines %s and %s run side by side closer than %g" % (
                                             diagram.describe(*first), diagram.describe(*second),
                                             0.5 * diagram.element_size))
        self.for_each_face(check)

    def test_rotated_and_scaled_copy_gives_the_same_diagram(self):
        about_normal = vtkTransform()
        about_normal.RotateZ(30)
        about_normal.Scale(3, 3, 3)
        oblique = vtkTransform()
        oblique.Translate(13.5, -7.25, 42.0)
        oblique.RotateWXYZ(30, 1, 2, 3)
        oblique.Scale(0.01, 0.01, 0.01)
        for label, transform, scale in (("about the normal, x3", about_normal, 3.0),
                                        ("about (1, 2, 3), x0.01, translated", oblique, 0.01)):
            for face in FACES:
                with self.subTest(face=face["name"], placement=label):
                    reference = face_diagram(face["name"])
                    moved = build_diagram(transformed(read(face["name"]), transform),
                                          face["element_size"] * scale)
                    same_lines(self, reference.end_points(), moved.end_points(), transform,
                               PLACEMENT_TOLERANCE * moved.output.GetLength())

    def test_showing_candidates_changes_no_split_line(self):
        identity = vtkTransform()
        for face in FACES:
            with self.subTest(face=face["name"]):
                shown = build_diagram(read(face["name"]), face["element_size"], show_candidates=True)
                same_lines(self, face_diagram(face["name"]).end_points(), shown.end_points(), identity,
                           PLACEMENT_TOLERANCE * shown.output.GetLength())

    def test_candidates_shown_are_free_points_the_mesher_takes(self):
        # Their ends once kept their loop's LoopId with BoundaryParameter -1: stage 4 refused
        # the point as no place on the input boundary.
        for name in ("l_shape", "plate_two_slots"):
            with self.subTest(face=name):
                shown = build_diagram(read(name), ELEMENT_SIZE[name], show_candidates=True)
                kinds = shown.output.GetCellData().GetArray("EdgeKind")
                ends = [shown.output.GetCell(c).GetPointId(1) for c in range(shown.output.GetNumberOfCells())
                        if kinds.GetValue(c) == 3]
                self.assertTrue(ends)
                loop_ids = shown.output.GetPointData().GetArray("LoopId")
                self.assertEqual({loop_ids.GetValue(end) for end in ends}, {-1})
                partitioner = vtkVirtualFacePartitioner()
                partitioner.SetInputData(shown.output)
                mesher = vtkSubmapTFIMesher()
                mesher.SetInputConnection(partitioner.GetOutputPort())
                errors = ErrorLog(partitioner, mesher)
                mesher.Update()
                self.assertEqual(errors.messages, [])
                self.assertGreater(mesher.GetOutput().GetNumberOfPolys(), 0)

    def test_dent_diagram_has_at_least_as_many_parts(self):
        # Dents and staircases start at reflex corners: on faces whose concavity is all bends
        # (virtual reflex vertices only, e.g. a circular hole) the dent diagram has nothing
        # to extend, and the comparison says nothing.
        for face in FACES:
            if face["reflex_corners"] == 0:
                continue
            with self.subTest(face=face["name"]):
                self.assertGreaterEqual(face_diagram(face["name"], DENT).part_count,
                                        face_diagram(face["name"]).part_count)


class DentVersusNotch(unittest.TestCase):
    def test_seven_step_staircase_dent_diagram_has_more_parts(self):
        face = staircase(7, 10.0)
        notch = build_diagram(face, 5.0, NOTCH)
        dent = build_diagram(face, 5.0, DENT)
        self.assertEqual(len(notch.reflex_ids()), 6)
        self.assertGreater(dent.part_count, notch.part_count)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
