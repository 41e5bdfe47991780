# SPDX-License-Identifier: GPL-3.0-or-later
"""The bad-input corpus: malformed and hostile inputs, each built here as polydata, with the
stage it is meant for and the words that stage's message must contain.

test_bad_input.py feeds every case to every stage and to the whole chain; docs/BAD_INPUT.md
records what each run says. Each case is a Case; CASES lists them in the table's order."""
import math

from vtkmodules.vtkCommonCore import vtkDoubleArray, vtkIdList, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm
from vtkmodules.vtkFiltersSources import vtkRegularPolygonSource

from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapTFIMesher,
                              vtkVirtualFacePartitioner)

STAGES = (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner, vtkSubmapTFIMesher)
ELEMENT_SIZE = 5.0

L_SHAPE = [(0, 0), (60, 0), (60, 20), (20, 20), (20, 50), (0, 50)]
SQUARE = [(0, 0), (10, 0), (10, 10), (0, 10)]
# The L with its outer corner cut off: its reflex vertex (20, 20) sees only the chamfer in
# the directions that resolve it.
CHAMFERED_L = [(35, 0), (60, 0), (60, 20), (20, 20), (20, 50), (0, 50), (0, 35)]
# A plate whose notch ends in a tip of 354 degrees at (20, 15): its narrow resolving sector
# holds no projection, node or vertex of the slanted bottom edge.
SHARP_NOTCH = [(0, 0), (40, 10), (40, 40), (20.5, 40), (20, 15), (19.5, 40), (0, 40)]
PLATE = [(0, 0), (60, 0), (60, 40), (0, 40)]
PLATE_HOLE = [(20, 10), (20, 30), (40, 30), (40, 10)]


class Case:
    """One bad input. `stage` (1-4) is the stage it is meant for; `words` must appear in that
    stage's error, or, with `valid`, in its warning (no words: no warning), the output then
    being a valid one. `parameters[k]` are set on stage k (SetName(value) calls) in every
    run: stage 1 gets ElementSize 5 unless it says otherwise. `face`, for a case built as a
    stage's output on a face (stage_output_of), builds that face: the chain and Submap Mesh
    then start from it, and the chain's stage `stage` must say the words too."""

    def __init__(self, name, what, build, stage=1, words=(), valid=False, parameters=None, face=None):
        self.name = name
        self.what = what
        self.build = build
        self.stage = stage
        self.words = words
        self.valid = valid
        self.face = face
        self.parameters = {1: {"ElementSize": ELEMENT_SIZE}}
        for stage_index, values in (parameters or {}).items():
            self.parameters.setdefault(stage_index, {}).update(values)


def polydata(loops, cell="line", close=True):
    """Polydata with one cell per loop of (x, y) or (x, y, z) points: a polyline that repeats
    its first point id at its end (close), an open polyline, or a polygon (cell="poly")."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    cells = vtkCellArray()
    for loop in loops:
        ids = [points.InsertNextPoint(*(tuple(p) + (0.0,) * (3 - len(p)))) for p in loop]
        cells.InsertNextCell(len(ids) + (1 if close and cell == "line" else 0),
                             ids + ([ids[0]] if close and cell == "line" else []))
    data = vtkPolyData()
    data.SetPoints(points)
    (data.SetPolys if cell == "poly" else data.SetLines)(cells)
    return data


def with_cell_array(data, name, values, array_type=vtkDoubleArray):
    """The polydata with a cell array of the given values (one per value, whatever the cells)."""
    array = array_type()
    array.SetName(name)
    for value in values:
        array.InsertNextValue(value)
    data.GetCellData().AddArray(array)
    return data


def moved(points, scale=1.0, offset=(0.0, 0.0)):
    return [(scale * x + offset[0], scale * y + offset[1]) for x, y in points]


def circle(count, radius):
    """Polydata with one closed polyline of `count` points on a circle (built in C++: 10^6
    points are too many for point-by-point insertion in a test)."""
    source = vtkRegularPolygonSource()
    source.SetNumberOfSides(count)
    source.SetRadius(radius)
    source.GeneratePolygonOff()
    source.GeneratePolylineOn()
    source.SetOutputPointsPrecision(vtkAlgorithm.DOUBLE_PRECISION)
    source.Update()
    return source.GetOutput()


def stage_output(stage, face=None):
    """A copy of stage `stage`'s output on a good face (the L shape at ElementSize 5), to be
    spoiled by a case."""
    filters = [cls() for cls in STAGES[:stage]]
    filters[0].SetInputData(face or polydata([L_SHAPE]))
    filters[0].SetElementSize(ELEMENT_SIZE)
    for before, after in zip(filters, filters[1:]):
        after.SetInputConnection(before.GetOutputPort())
    filters[-1].Update()
    copy = vtkPolyData()
    copy.DeepCopy(filters[-1].GetOutput())
    return copy


def stage_output_of(stage, face):
    """A builder of stage `stage`'s output on the face `face()` builds."""
    return lambda: stage_output(stage, face())


def l_shape():
    return polydata([L_SHAPE])


def spoiled(stage, spoil, face=None):
    """A builder of stage `stage`'s output with `spoil(data)` applied to it."""
    def build():
        data = stage_output(stage, face)
        spoil(data)
        return data
    return build


def remove_point_array(name):
    return lambda data: data.GetPointData().RemoveArray(name)


def remove_cell_array(name):
    return lambda data: data.GetCellData().RemoveArray(name)


def remove_field_array(name):
    return lambda data: data.GetFieldData().RemoveArray(name)


def shorten(attributes, name):
    """Drops the last value of an array of the data's point, cell or field data."""
    def spoil(data):
        array = getattr(data, "Get" + attributes)().GetArray(name)
        array.SetNumberOfTuples(array.GetNumberOfTuples() - 1)
    return spoil


def replace_field_array(name, array):
    def spoil(data):
        array.SetName(name)
        data.GetFieldData().RemoveArray(name)
        data.GetFieldData().AddArray(array)
    return spoil


def string_array(*values):
    array = vtkStringArray()
    for value in values:
        array.InsertNextValue(value)
    return array


def double_array(*values, components=1):
    array = vtkDoubleArray()
    array.SetNumberOfComponents(components)
    for value in values:
        array.InsertNextValue(value)
    return array


def as_doubles_with(attributes, name, value, first_line=False):
    """Replaces an array of the data's point or cell data by a double copy with its first
    value (or that of the first line cell) set to `value`: ids are integer arrays, and NaN
    and 1e300 need doubles."""
    def spoil(data):
        original = getattr(data, "Get" + attributes)().GetArray(name)
        doubles = vtkDoubleArray()
        doubles.DeepCopy(original)
        doubles.SetName(name)
        doubles.SetTuple1(data.GetNumberOfVerts() if first_line else 0, value)
        getattr(data, "Get" + attributes)().RemoveArray(name)
        getattr(data, "Get" + attributes)().AddArray(doubles)
    return spoil


def set_point_value(name, value, point=0):
    return lambda data: data.GetPointData().GetArray(name).SetTuple1(point, value)


def replace_point_array_by_strings(name):
    def spoil(data):
        count = data.GetPointData().GetArray(name).GetNumberOfTuples()
        data.GetPointData().RemoveArray(name)
        strings = string_array(*(["corner"] * count))
        strings.SetName(name)
        data.GetPointData().AddArray(strings)
    return spoil


def point_outside_the_points(data):
    """The first cell of the data refers to a point id past the last point."""
    cells = data.GetPolys() if data.GetNumberOfPolys() else data.GetLines()
    connectivity = cells.GetConnectivityArray()
    connectivity.SetTuple1(1, data.GetNumberOfPoints() + 7)


def cell_past_the_points():
    data = polydata([L_SHAPE])
    point_outside_the_points(data)
    return data


def points_only():
    data = polydata([L_SHAPE])
    data.SetLines(vtkCellArray())
    return data


def vertex_cells_only():
    data = points_only()
    verts = vtkCellArray()
    for i in range(data.GetNumberOfPoints()):
        verts.InsertNextCell(1, [i])
    data.SetVerts(verts)
    return data


def with_strip():
    data = polydata([L_SHAPE])
    strips = vtkCellArray()
    strips.InsertNextCell(4, [0, 1, 5, 2])
    data.SetStrips(strips)
    return data


def polygon_and_polyline():
    """Two faces side by side, one a polygon cell, one a closed polyline."""
    data = polydata([L_SHAPE])
    polygon = polydata([moved(SQUARE, offset=(100, 0))], cell="poly")
    ids = [data.GetPoints().InsertNextPoint(polygon.GetPoint(i)) for i in range(4)]
    polys = vtkCellArray()
    polys.InsertNextCell(4, ids)
    data.SetPolys(polys)
    return data


def branching():
    """Three open polylines meeting at (10, 0)."""
    return polydata([[(0, 0), (10, 0)], [(10, 0), (20, 0), (20, 10), (0, 10), (0, 0)],
                     [(10, 0), (10, -10)]], close=False)


def slit():
    """A square with a zero-width slit from its bottom edge up to its middle."""
    return polydata([[(0, 0), (5, 0), (5, 5), (5, 0), (10, 0), (10, 10), (0, 10)]])


def spike():
    """A square with a zero-width spike out of its right edge."""
    return polydata([[(0, 0), (10, 0), (10, 5), (20, 5), (10, 5), (10, 10), (0, 10)]])


def nested_faces():
    """A plate with a hole, an island in the hole, and a hole in the island: two faces."""
    return polydata([moved(SQUARE, 10.0), moved(SQUARE, 6.0, (20, 20))[::-1], moved(SQUARE, 4.0, (30, 30)),
                     moved(SQUARE, 1.0, (45, 45))[::-1]])


def hole_in_hole():
    """One face (FaceId 0 on every loop) whose second hole lies in its first."""
    data = polydata([moved(SQUARE, 10.0), moved(SQUARE, 6.0, (20, 20)), moved(SQUARE, 2.0, (30, 30))])
    return with_cell_array(data, "FaceId", [0, 0, 0])


def non_planar():
    return polydata([[(0, 0, 0), (60, 0, 0), (60, 20, 0), (20, 20, 5), (20, 50, 0), (0, 50, 0)]])


def hole_in_another_plane():
    data = polydata([PLATE, [(x, y, 3.0) for x, y in PLATE_HOLE]])
    return with_cell_array(data, "FaceId", [0, 0])


def chamfered_l():
    return polydata([CHAMFERED_L])


def sharp_notch():
    return polydata([SHARP_NOTCH])


def frozen_rectangle():
    """A 40 x 20 rectangle of four open polylines, one a side, with FrozenCount 3 on the
    bottom and 5 on the top: the rectangle is one map, whose opposite sides need equal counts."""
    data = polydata([[(0, 0), (40, 0)], [(40, 0), (40, 20)], [(40, 20), (0, 20)], [(0, 20), (0, 0)]], close=False)
    return with_cell_array(data, "FrozenCount", [3, 0, 5, 0])


def field_value_as_double(name, value):
    """Replaces a field array by a double copy with its first value set to `value` (counts
    are integer arrays, and NaN and fractions need doubles)."""
    def spoil(data):
        doubles = vtkDoubleArray()
        doubles.DeepCopy(data.GetFieldData().GetArray(name))
        doubles.SetTuple1(0, value)
        replace_field_array(name, doubles)(data)
    return spoil


def keep_virtual_faces(kept):
    """Keeps the polygons (stage 3's virtual faces) listed, in that order, a polygon listed
    twice kept twice, with their cell data."""
    def spoil(data):
        source = vtkPolyData()
        source.DeepCopy(data)
        ids = vtkIdList()
        polys = vtkCellArray()
        for k in kept:
            source.GetPolys().GetCellAtId(k, ids)
            polys.InsertNextCell(ids)
        data.SetPolys(polys)
        cell_data = data.GetCellData()
        cell_data.CopyAllocate(source.GetCellData(), len(kept))
        for cell, k in enumerate(kept):
            cell_data.CopyData(source.GetCellData(), source.GetNumberOfVerts() + source.GetNumberOfLines() + k, cell)
    return spoil


def turn_over_first_virtual_face(data):
    ids = vtkIdList()
    data.GetPolys().GetCellAtId(0, ids)
    reversed_ids = [ids.GetId(k) for k in range(ids.GetNumberOfIds())][::-1]
    data.GetPolys().ReplaceCellAtId(0, len(reversed_ids), reversed_ids)


def points_moved(turn_degrees=0.0, lift=0.0, slide=0.0):
    """Moves the data's points (turned about the x-axis, then lifted along z and slid along
    x), leaving stage 1's records of the face frame and of the input boundary as they were."""
    def spoil(data):
        cosine, sine = math.cos(math.radians(turn_degrees)), math.sin(math.radians(turn_degrees))
        points = data.GetPoints()
        for p in range(points.GetNumberOfPoints()):
            x, y, z = points.GetPoint(p)
            points.SetPoint(p, x + slide, cosine * y - sine * z, sine * y + cosine * z + lift)
    return spoil


def stage_output_with_field(stage, name, array):
    return spoiled(stage, replace_field_array(name, array))


CASES = [
    # The input itself.
    Case("empty_polydata", "a vtkPolyData with nothing in it", vtkPolyData, words=("empty",)),
    Case("points_without_cells", "the L's points, no cells", points_only, words=("empty",)),
    Case("vertex_cells_only", "one vertex cell per point, no lines or polygons", vertex_cells_only,
         words=("no loops",)),
    Case("open_polyline", "one polyline whose ends do not meet", lambda: polydata([L_SHAPE], close=False),
         words=("open polyline", "input cell 0")),
    Case("open_chains_apart", "two open polylines whose ends do not meet",
         lambda: polydata([[(0, 0), (10, 0), (10, 10)], [(10, 10.5), (0, 10), (0, 0.5)]], close=False),
         words=("open polyline",)),
    Case("branching_polylines", "three open polylines meeting at one point", branching,
         words=("open polylines", "meet")),
    Case("single_point_polyline", "a polyline of one point", lambda: polydata([[(0, 0)]], close=False),
         words=("fewer than 2 points",)),
    Case("two_point_loop", "a closed polyline of two points", lambda: polydata([[(0, 0), (10, 0)]]),
         words=("input cell 0",)),
    Case("cell_past_the_points", "a polyline that names a point id past the last point", cell_past_the_points,
         words=("refers to point",)),
    Case("triangle_strips", "the L as a polyline plus a triangle strip", with_strip, words=("triangle strips",)),
    Case("polygon_and_polyline", "two faces, one a polygon cell, one a closed polyline",
         polygon_and_polyline, valid=True),
    # Self-intersections and touching.
    Case("self_intersecting_loop", "a loop whose edges cross",
         lambda: polydata([[(0, 0), (20, 0), (20, 20), (10, -5), (0, 20)]]), words=("intersects itself",)),
    Case("bow_tie", "a bow-tie: four points, two edges crossing",
         lambda: polydata([[(0, 0), (10, 10), (10, 0), (0, 10)]]), words=("zero area", "bow-tie")),
    Case("crossing_loops", "two squares that overlap",
         lambda: polydata([moved(SQUARE, 2.0), moved(SQUARE, 2.0, (10, 10))]), words=("touch or cross",)),
    Case("loops_touching_at_a_corner", "two squares sharing one corner point",
         lambda: polydata([SQUARE, moved(SQUARE, offset=(10, 10))]), words=("touch",)),
    Case("hole_touching_the_outer_loop", "a hole whose corner lies on the outer loop's edge",
         lambda: polydata([PLATE, [(20, 0), (20, 30), (40, 30), (40, 10)]]), words=("touch",)),
    Case("nested_holes", "a plate, a hole, an island in the hole, a hole in the island: two faces",
         nested_faces, valid=True),
    Case("hole_inside_a_hole", "one face (by FaceId) whose second hole lies inside its first",
         hole_in_hole, words=("inside the hole",)),
    # Degenerate geometry.
    Case("duplicate_consecutive_points", "the L with one point repeated",
         lambda: polydata([L_SHAPE[:3] + [L_SHAPE[2]] + L_SHAPE[3:]]), words=("duplicate consecutive points",)),
    Case("near_duplicate_points", "the L with a point 1e-13 from the next (closer than 1e-12 l_c)",
         lambda: polydata([L_SHAPE[:3] + [(60, 20 - 1e-13)] + L_SHAPE[3:]]), words=("duplicate", "apart")),
    Case("collinear_points", "a square with three extra points along an edge",
         lambda: polydata([[(0, 0), (2, 0), (5, 0), (7, 0), (10, 0), (10, 10), (0, 10)]]), valid=True),
    Case("zero_area", "a loop whose points all lie on one line",
         lambda: polydata([[(0, 0), (10, 0), (20, 0), (5, 0)]]), words=("zero area",)),
    Case("zero_width_slit", "a square with a zero-width slit into it", slit, words=("intersects itself",)),
    Case("zero_width_spike", "a square with a zero-width spike out of it", spike, words=("intersects itself",)),
    Case("nan_coordinate", "the L with one coordinate NaN",
         lambda: polydata([L_SHAPE[:2] + [(math.nan, 20)] + L_SHAPE[3:]]), words=("non-finite",)),
    Case("infinite_coordinate", "the L with one coordinate +Inf",
         lambda: polydata([L_SHAPE[:2] + [(60, math.inf)] + L_SHAPE[3:]]), words=("non-finite",)),
    Case("far_from_the_origin", "the L moved to (1e15, 1e15)", lambda: polydata([moved(L_SHAPE, 1.0, (1e15, 1e15))]),
         valid=True),
    Case("tiny_face", "the L scaled by 1e-15, ElementSize 5e-15", lambda: polydata([moved(L_SHAPE, 1e-15)]),
         valid=True, parameters={1: {"ElementSize": 5e-15}}),
    Case("minute_face", "the L scaled by 1e-100, ElementSize 5e-100", lambda: polydata([moved(L_SHAPE, 1e-100)]),
         valid=True, parameters={1: {"ElementSize": 5e-100}}),
    Case("huge_face", "the L scaled by 1e98, ElementSize 5e98", lambda: polydata([moved(L_SHAPE, 1e98)]),
         valid=True, parameters={1: {"ElementSize": 5e98}}),
    Case("face_too_small_for_doubles", "the L scaled by 1e-120, ElementSize 5e-120",
         lambda: polydata([moved(L_SHAPE, 1e-120)]), words=("across", "double precision"),
         parameters={1: {"ElementSize": 5e-120}}),
    Case("face_too_large_for_doubles", "the L scaled by 1e120, ElementSize 5e120",
         lambda: polydata([moved(L_SHAPE, 1e120)]), words=("across", "double precision"),
         parameters={1: {"ElementSize": 5e120}}),
    Case("sliver", "a rectangle 1e6 long and 1e-6 wide, ElementSize 1e4",
         lambda: polydata([[(0, 0), (1e6, 0), (1e6, 1e-6), (0, 1e-6)]]), words=("apart",),
         parameters={1: {"ElementSize": 1e4}}),
    Case("non_planar_loop", "the L with its reflex corner lifted 5 out of the plane", non_planar,
         words=("not planar",)),
    Case("hole_in_another_plane", "a plate and its hole (one FaceId) 3 apart in z", hole_in_another_plane,
         words=("plane",)),
    Case("million_points_tiny_element", "a circle of 10^6 points at ElementSize 1e-9",
         lambda: circle(1000000, 1000.0), words=("MaximumNodeCount",), parameters={1: {"ElementSize": 1e-9}}),
    # Input cell arrays.
    Case("face_id_wrong_size", "a FaceId cell array of 2 values for 1 cell",
         lambda: with_cell_array(polydata([L_SHAPE]), "FaceId", [0, 1]), words=("FaceId", "2 values")),
    Case("face_id_not_an_integer", "a FaceId of 0.5",
         lambda: with_cell_array(polydata([L_SHAPE]), "FaceId", [0.5]), words=("FaceId", "whole number")),
    Case("target_size_negative", "a TargetSize of -1",
         lambda: with_cell_array(polydata([L_SHAPE]), "TargetSize", [-1.0]), words=("TargetSize", "input cell 0")),
    Case("target_size_nan", "a TargetSize of NaN",
         lambda: with_cell_array(polydata([L_SHAPE]), "TargetSize", [math.nan]), words=("TargetSize", "nan")),
    Case("frozen_count_fractional", "a FrozenCount of 2.5",
         lambda: with_cell_array(polydata([L_SHAPE]), "FrozenCount", [2.5]), words=("FrozenCount", "whole number")),
    # Parameters at and beyond their ranges.
    Case("element_size_zero", "ElementSize 0", lambda: polydata([L_SHAPE]), words=("ElementSize",),
         parameters={1: {"ElementSize": 0.0}}),
    Case("element_size_nan", "ElementSize NaN", lambda: polydata([L_SHAPE]), words=("ElementSize",),
         parameters={1: {"ElementSize": math.nan}}),
    Case("element_size_infinite", "ElementSize +Inf", lambda: polydata([L_SHAPE]), words=("ElementSize",),
         parameters={1: {"ElementSize": math.inf}}),
    Case("detection_size_factor_nan", "DetectionSizeFactor NaN (the clamp lets NaN through)",
         lambda: polydata([L_SHAPE]), words=("DetectionSizeFactor",),
         parameters={1: {"DetectionSizeFactor": math.nan}}),
    Case("marker_parameters_at_their_limits", "AngleTolerance 89, FeatureAngle 179, DetectionSizeFactor 0.05",
         lambda: polydata([L_SHAPE]), valid=True,
         parameters={1: {"AngleTolerance": 89.0, "FeatureAngle": 179.0, "DetectionSizeFactor": 0.05}}),
    Case("maximum_node_count_one", "MaximumNodeCount 1", lambda: polydata([L_SHAPE]), words=("MaximumNodeCount",),
         parameters={1: {"MaximumNodeCount": 1}}),
    Case("split_angle_tolerance_nan", "stage 1's output, stage 2's SplitAngleTolerance NaN", stage_output_of(1, l_shape),
         face=l_shape, stage=2, words=("SplitAngleTolerance",), parameters={2: {"SplitAngleTolerance": math.nan}}),
    Case("split_weights_nan", "stage 1's output, stage 2's AngleWeight and LengthWeight NaN", stage_output_of(1, l_shape),
         face=l_shape, stage=2, words=("AngleWeight",), parameters={2: {"AngleWeight": math.nan, "LengthWeight": math.nan}}),
    Case("min_edge_end_distance_huge", "stage 1's output of a chamfered L, stage 2's MinEdgeEndDistance 1e6: "
         "no line keeps it", stage_output_of(1, chamfered_l), face=chamfered_l, stage=2, valid=True,
         words=("MinEdgeEndDistance", "(20, 20, 0)"), parameters={2: {"MinEdgeEndDistance": 1e6}}),
    Case("sharp_notch", "stage 1's output of a plate with a 2-degree notch over a slanted edge: no projection, "
         "node or vertex resolves the notch's tip", stage_output_of(1, sharp_notch), face=sharp_notch, stage=2,
         valid=True, words=("middle of their resolving sector", "(20, 15, 0)")),
    Case("mesher_element_size_tiny", "stage 3's output, stage 4's ElementSize 1e-9 (10^21 quads)",
         stage_output_of(3, l_shape), face=l_shape, stage=4, words=("element size", "MaximumNodeCount"),
         parameters={4: {"ElementSize": 1e-9}}),
    Case("mesher_smoothing_threshold_nan", "stage 3's output, stage 4's SmoothingThreshold NaN",
         stage_output_of(3, l_shape), face=l_shape, stage=4, words=("SmoothingThreshold",),
         parameters={4: {"SmoothingThreshold": math.nan}}),
    Case("mesher_element_size_zero", "stage 3's output, stage 4's ElementSize 0: the input's ElementSize",
         stage_output_of(3, l_shape), face=l_shape, stage=4, valid=True, parameters={4: {"ElementSize": 0.0}}),
    Case("mesher_element_size_negative", "stage 3's output, stage 4's ElementSize -3: the input's ElementSize",
         stage_output_of(3, l_shape), face=l_shape, stage=4, valid=True, parameters={4: {"ElementSize": -3.0}}),
    Case("mesher_element_size_nan", "stage 3's output, stage 4's ElementSize NaN", stage_output_of(3, l_shape),
         face=l_shape, stage=4, words=("ElementSize", "nan"), parameters={4: {"ElementSize": math.nan}}),
    Case("mesher_element_size_infinite", "stage 3's output, stage 4's ElementSize +Inf", stage_output_of(3, l_shape),
         face=l_shape, stage=4, words=("element size", "inf"), parameters={4: {"ElementSize": math.inf}}),
    Case("frozen_counts_contradicting_a_map", "a rectangle of four polylines, FrozenCount 3 on its bottom and 5 on "
         "its top: no mesh of the one map", stage_output_of(3, frozen_rectangle), face=frozen_rectangle, stage=4,
         words=("no integer counts", "frozen", "opposite sides", "virtual face 0")),
    # Arrays between the stages: missing, wrongly typed, wrongly sized.
    Case("stage1_without_vertex_kind", "stage 1's output without VertexKind", spoiled(1, remove_point_array("VertexKind")),
         stage=2, words=("VertexKind",)),
    Case("stage1_vertex_kind_strings", "stage 1's output with VertexKind a string array",
         spoiled(1, replace_point_array_by_strings("VertexKind")), stage=2, words=("VertexKind",)),
    Case("stage1_short_loop_id", "stage 1's output with LoopId one value short", spoiled(1, shorten("PointData", "LoopId")),
         stage=2, words=("LoopId",)),
    Case("stage1_loop_id_nan", "stage 1's output with a LoopId of NaN", spoiled(1, set_point_value("LoopId", math.nan)),
         stage=2, words=("LoopId",)),
    Case("stage1_face_id_nan", "stage 1's output with a FaceId of NaN",
         spoiled(1, as_doubles_with("PointData", "FaceId", math.nan)), stage=2, words=("FaceId", "whole number")),
    Case("stage1_vertex_kind_9", "stage 1's output with a VertexKind of 9",
         spoiled(1, as_doubles_with("PointData", "VertexKind", 9)), stage=2, words=("VertexKind", "not one of 0..6")),
    Case("stage1_without_element_size", "stage 1's output without the ElementSize field value",
         spoiled(1, remove_field_array("ElementSize")), stage=2, words=("ElementSize",)),
    Case("stage1_element_size_string", "stage 1's output with ElementSize a string array",
         stage_output_with_field(1, "ElementSize", string_array("5")), stage=2, words=("ElementSize", "not a number")),
    Case("stage1_element_size_three_values", "stage 1's output with ElementSize of three values",
         stage_output_with_field(1, "ElementSize", double_array(5, 5, 5)), stage=2, words=("ElementSize", "3 values")),
    Case("stage1_without_feature_angle", "stage 1's output without the FeatureAngle field value",
         spoiled(1, remove_field_array("FeatureAngle")), stage=2, words=("FeatureAngle",)),
    Case("stage1_without_input_loop_points", "stage 1's output without InputLoopPoints",
         spoiled(1, remove_field_array("InputLoopPoints")), stage=2, words=("InputLoopPoints",)),
    Case("stage2_without_edge_kind", "stage 2's output without EdgeKind", spoiled(2, remove_cell_array("EdgeKind")),
         stage=3, words=("EdgeKind",)),
    Case("stage2_short_edge_kind", "stage 2's output with EdgeKind one value short",
         spoiled(2, shorten("CellData", "EdgeKind")), stage=3, words=("EdgeKind",)),
    Case("stage2_edge_kind_nan", "stage 2's output with an EdgeKind of NaN",
         spoiled(2, as_doubles_with("CellData", "EdgeKind", math.nan, first_line=True)), stage=3, words=("EdgeKind", "whole number")),
    Case("stage2_face_id_huge", "stage 2's output with a FaceId of 1e300",
         spoiled(2, as_doubles_with("CellData", "FaceId", 1e300, first_line=True)), stage=3, words=("FaceId", "whole number")),
    Case("stage2_short_vertex_kind", "stage 2's output with VertexKind one value short",
         spoiled(2, shorten("PointData", "VertexKind")), stage=3, words=("VertexKind",)),
    Case("stage2_without_split_angle_tolerance", "stage 2's output without SplitAngleTolerance",
         spoiled(2, remove_field_array("SplitAngleTolerance")), stage=3, words=("SplitAngleTolerance",)),
    Case("stage2_element_size_nan", "stage 2's output with ElementSize NaN",
         stage_output_with_field(2, "ElementSize", double_array(math.nan)), stage=3, words=("ElementSize",)),
    Case("stage3_without_virtual_face_id", "stage 3's output without VirtualFaceId",
         spoiled(3, remove_cell_array("VirtualFaceId")), stage=4, words=("VirtualFaceId",)),
    Case("stage3_virtual_face_id_nan", "stage 3's output with a VirtualFaceId of NaN",
         spoiled(3, as_doubles_with("CellData", "VirtualFaceId", math.nan)), stage=4,
         words=("VirtualFaceId", "whole number")),
    Case("stage3_vertex_kind_300", "stage 3's output with a VertexKind of 300",
         spoiled(3, as_doubles_with("PointData", "VertexKind", 300)), stage=4, words=("VertexKind", "300")),
    Case("stage3_short_loop_id", "stage 3's output with LoopId one value short",
         spoiled(3, shorten("PointData", "LoopId")), stage=4, words=("LoopId",)),
    Case("stage3_short_boundary_parameter", "stage 3's output with BoundaryParameter one value short",
         spoiled(3, shorten("PointData", "BoundaryParameter")), stage=4, words=("BoundaryParameter",)),
    Case("stage3_boundary_parameter_nan", "stage 3's output with a BoundaryParameter of NaN",
         spoiled(3, set_point_value("BoundaryParameter", math.nan)), stage=4, words=("BoundaryParameter",)),
    Case("stage3_short_input_loop_offsets", "stage 3's output with InputLoopOffsets one value short",
         spoiled(3, shorten("FieldData", "InputLoopOffsets")), stage=4, words=("InputLoop",)),
    Case("stage3_polygon_past_the_points", "stage 3's output with a polygon naming a point past the last",
         spoiled(3, point_outside_the_points), stage=4, words=("refers to point",)),
    Case("stage3_element_size_string", "stage 3's output with ElementSize a string array",
         stage_output_with_field(3, "ElementSize", string_array("5")), stage=4, words=("ElementSize",)),
    Case("stage3_without_face_id", "stage 3's output without the FaceId cell array",
         spoiled(3, remove_cell_array("FaceId")), stage=4, words=("FaceId",)),
    Case("stage3_without_vertex_kind", "stage 3's output without VertexKind",
         spoiled(3, remove_point_array("VertexKind")), stage=4, words=("VertexKind",)),
    Case("stage3_without_input_loop_points", "stage 3's output without InputLoopPoints: nodes on stage 1's chords",
         spoiled(3, remove_field_array("InputLoopPoints")), stage=4, valid=True, words=("InputLoopPoints", "chords")),
    Case("stage3_without_target_sizes", "stage 3's output without InputSegmentTargetSize",
         spoiled(3, remove_field_array("InputSegmentTargetSize")), stage=4, words=("InputSegmentTargetSize",)),
    Case("stage3_short_frozen_counts", "stage 3's output with InputSegmentFrozenCount one value short",
         spoiled(3, shorten("FieldData", "InputSegmentFrozenCount")), stage=4, words=("do not fit together",)),
    Case("stage3_target_size_negative", "stage 3's output with an InputSegmentTargetSize of -1",
         spoiled(3, field_value_as_double("InputSegmentTargetSize", -1.0)), stage=4,
         words=("input cell 0", "TargetSize of -1", "InputSegmentTargetSize")),
    Case("stage3_target_size_nan", "stage 3's output with an InputSegmentTargetSize of NaN",
         spoiled(3, field_value_as_double("InputSegmentTargetSize", math.nan)), stage=4,
         words=("input cell 0", "TargetSize of nan", "InputSegmentTargetSize")),
    Case("stage3_frozen_count_nan", "stage 3's output with an InputSegmentFrozenCount of NaN",
         spoiled(3, field_value_as_double("InputSegmentFrozenCount", math.nan)), stage=4,
         words=("input cell 0", "FrozenCount of nan", "InputSegmentFrozenCount")),
    Case("stage3_frozen_count_fractional", "stage 3's output with an InputSegmentFrozenCount of 2.5",
         spoiled(3, field_value_as_double("InputSegmentFrozenCount", 2.5)), stage=4,
         words=("FrozenCount of 2.5", "whole number")),
    # Partitions that do not tile their face.
    Case("stage3_virtual_face_missing", "stage 3's output without its second virtual face: a gap",
         spoiled(3, keep_virtual_faces([0])), stage=4, words=("cover an area", "face 0", "do not partition")),
    Case("stage3_virtual_face_twice", "stage 3's output with its second virtual face twice: an overlap",
         spoiled(3, keep_virtual_faces([0, 1, 1])), stage=4, words=("belongs to 3 virtual faces",)),
    Case("stage3_virtual_face_turned_over", "stage 3's output with its first virtual face walked clockwise",
         spoiled(3, turn_over_first_virtual_face), stage=4, words=("turned over",)),
    # Stage 1's record of the face frames, and points moved off it after stage 1.
    Case("stage1_lifted_off_its_frame", "stage 1's output moved 1 along the face normal (its FaceFrame record kept)",
         spoiled(1, points_moved(lift=1.0)), stage=2,
         words=("loop 0 of face 0", "lies off the plane of its frame", "FaceFrame")),
    Case("stage2_turned_off_its_frame", "stage 2's output turned 10 degrees out of its plane (its FaceFrame record kept)",
         spoiled(2, points_moved(turn_degrees=10.0)), stage=3,
         words=("face 0", "lies off the plane of its frame", "FaceFrame")),
    Case("stage3_lifted_off_its_frame", "stage 3's output moved 1 along the face normal (its FaceFrame record kept)",
         spoiled(3, points_moved(lift=1.0)), stage=4,
         words=("face 0", "lies off the plane of its frame", "FaceFrame")),
    Case("stage3_slid_in_its_plane", "stage 3's output moved 30 along x, in its plane (stage 1's record of the "
         "input boundary kept)", spoiled(3, points_moved(slide=30.0)), stage=4,
         words=("point 0 lies 30 from the point of the input boundary", "twice stage 1's ElementSize")),
    Case("stage1_frame_without_face_ids", "stage 1's output without FaceFrameFaceId (FaceFrame kept)",
         spoiled(1, remove_field_array("FaceFrameFaceId")), stage=2, words=("FaceFrameFaceId", "must both be there")),
    Case("stage2_frame_of_another_face", "stage 2's output whose FaceFrame record is for face 7",
         stage_output_with_field(2, "FaceFrameFaceId", double_array(7)), stage=3, words=("no frame for face 0",)),
    Case("stage3_frame_not_orthonormal", "stage 3's output whose FaceFrame has u twice as long",
         stage_output_with_field(3, "FaceFrame", double_array(0, 0, 0, 2, 0, 0, 0, 1, 0, 0, 0, 1, components=12)), stage=4,
         words=("FaceFrame", "orthonormal")),
    # A stage fed another stage's output, out of order.
    Case("stage1_output_to_stage3", "stage 1's output fed to stage 3", lambda: stage_output(1), stage=3,
         words=("EdgeKind",)),
    Case("stage2_output_to_stage4", "stage 2's output fed to stage 4", lambda: stage_output(2), stage=4,
         words=("VirtualFaceId",)),
    Case("stage3_output_to_stage2", "stage 3's output fed to stage 2", lambda: stage_output(3), stage=2,
         words=("loop",)),
    Case("stage4_output_to_stage3", "stage 4's mesh fed to stage 3", lambda: stage_output(4), stage=3,
         words=("EdgeKind",)),
    Case("stage4_output_to_stage1", "stage 4's mesh (quads as polygon cells) fed to stage 1",
         lambda: stage_output(4), stage=1, words=("touch",)),
]
