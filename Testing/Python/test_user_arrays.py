# SPDX-License-Identifier: GPL-3.0-or-later
"""The input's own arrays through the four stages and the one-step filter
(docs/DATA_CONTRACT.md, "The input's own arrays"): a Temperature point array linear in x
(so that interpolation along the input edges is exactly checkable), a BoundaryTag per input
edge and a MaterialId per face, on plate_two_slots given edge by edge (two rectangular
holes), on plate_circle_hole (a faceted hole: mesh edges span several input segments), and
on two faces at once, one of them a polygon cell. Point arrays keep their type and
components; names of the pipeline's own arrays and string arrays are left out with a
warning; the mesh's geometry does not change.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import math
import unittest

from vtkmodules.vtkCommonCore import (vtkDoubleArray, vtkFloatArray, vtkIdList, vtkIntArray, vtkObject, vtkPoints,
                                      vtkStringArray)
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog, read
from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapMesh, vtkSubmapTFIMesher,
                              vtkVirtualFacePartitioner)

RELATIVE = 1e-9
MATERIAL = 7


def temperature(point):
    return 2.0 * point[0] + 100.0


def cell_ids(polydata, cell):
    ids = vtkIdList()
    polydata.GetCellPoints(cell, ids)
    return [ids.GetId(k) for k in range(ids.GetNumberOfIds())]


def add_point_arrays(polydata):
    """Temperature (double, linear in x), Velocity (float, 3 components: x, y, 1),
    NodeTag (int: 3 at every point), a VertexKind and a string Label (both left out)."""
    n = polydata.GetNumberOfPoints()
    temperatures, velocity, tags, clash, label = (vtkDoubleArray(), vtkFloatArray(), vtkIntArray(),
                                                  vtkDoubleArray(), vtkStringArray())
    for array, name in ((temperatures, "Temperature"), (velocity, "Velocity"), (tags, "NodeTag"),
                        (clash, "VertexKind"), (label, "Label")):
        array.SetName(name)
    velocity.SetNumberOfComponents(3)
    for i in range(n):
        p = polydata.GetPoint(i)
        temperatures.InsertNextValue(temperature(p))
        velocity.InsertNextTuple3(p[0], p[1], 1.0)
        tags.InsertNextValue(3)
        clash.InsertNextValue(99.0)
        label.InsertNextValue("p%d" % i)
    for array in (temperatures, velocity, tags, clash, label):
        polydata.GetPointData().AddArray(array)


def edge_by_edge(polydata, first_tag):
    """The face's closed polylines as one line cell per edge: BoundaryTag first_tag, first_tag
    + 1, ... in cell order, MaterialId 7 on all; with the point arrays."""
    lines, tags, materials = vtkCellArray(), vtkIntArray(), vtkIntArray()
    tags.SetName("BoundaryTag")
    materials.SetName("MaterialId")
    for c in range(polydata.GetNumberOfCells()):
        ids = cell_ids(polydata, c)
        if ids[0] == ids[-1]:
            ids = ids[:-1]
        for k in range(len(ids)):
            lines.InsertNextCell(2, [ids[k], ids[(k + 1) % len(ids)]])
            tags.InsertNextValue(first_tag + tags.GetNumberOfTuples())
            materials.InsertNextValue(MATERIAL)
    result = vtkPolyData()
    result.SetPoints(polydata.GetPoints())
    result.SetLines(lines)
    result.GetCellData().AddArray(tags)
    result.GetCellData().AddArray(materials)
    add_point_arrays(result)
    return result


def per_loop(polydata, tags, material, polygon=False):
    """The face's loops as they are (or as polygon cells), BoundaryTag tags[c] and MaterialId
    `material` on cell c; with the point arrays."""
    result = vtkPolyData()
    result.DeepCopy(polydata)
    if polygon:
        polys = vtkCellArray()
        for c in range(polydata.GetNumberOfCells()):
            ids = cell_ids(polydata, c)
            polys.InsertNextCell(len(ids) - 1, ids[:-1])
        result.SetLines(vtkCellArray())
        result.SetPolys(polys)
    tag_array, materials = vtkIntArray(), vtkIntArray()
    tag_array.SetName("BoundaryTag")
    materials.SetName("MaterialId")
    for c in range(polydata.GetNumberOfCells()):
        tag_array.InsertNextValue(tags[c])
        materials.InsertNextValue(material)
    result.GetCellData().AddArray(tag_array)
    result.GetCellData().AddArray(materials)
    add_point_arrays(result)
    return result


def appended(*faces):
    """The faces in one polydata (their point ids offset, the cell arrays appended)."""
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    append = vtkAppendPolyData()
    for face in faces:
        append.AddInputData(face)
    append.Update()
    return append.GetOutput()


def shifted(polydata, dx):
    result = vtkPolyData()
    result.DeepCopy(polydata)
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for i in range(polydata.GetNumberOfPoints()):
        p = polydata.GetPoint(i)
        points.InsertNextPoint(p[0] + dx, p[1], p[2])
    result.SetPoints(points)
    return result


def run(polydata, element_size, boundary_edges=True):
    """The four stages: their outputs, the errors and the warnings they reported."""
    stages = [vtkConcavityMarker(), vtkNotchDiagramBuilder(), vtkVirtualFacePartitioner(), vtkSubmapTFIMesher()]
    stages[0].SetInputData(polydata)
    stages[0].SetElementSize(element_size)
    for before, after in zip(stages, stages[1:]):
        after.SetInputConnection(before.GetOutputPort())
    stages[2].SetShowVirtualEdges(True)
    stages[3].SetOutputBoundaryEdges(boundary_edges)
    errors, warnings = ErrorLog(*stages), ErrorLog(*stages, event="WarningEvent")
    stages[3].Update()
    return [stage.GetOutput() for stage in stages], errors.messages, warnings.messages


def segment_distance(p, a, b):
    ab = [b[k] - a[k] for k in range(3)]
    t = min(1.0, max(0.0, sum((p[k] - a[k]) * ab[k] for k in range(3)) / sum(x * x for x in ab)))
    return math.dist(p, [a[k] + t * ab[k] for k in range(3)])


def nearest_cell_tag(faces, p):
    """The BoundaryTag of the input cell nearest p."""
    def distance(c):
        ids = cell_ids(faces, c)
        ids = ids + [ids[0]] if ids[0] != ids[-1] and len(ids) > 2 else ids
        return min(segment_distance(p, faces.GetPoint(a), faces.GetPoint(b)) for a, b in zip(ids, ids[1:]))
    nearest = min(range(faces.GetNumberOfCells()), key=distance)
    return faces.GetCellData().GetArray("BoundaryTag").GetValue(nearest)


def input_boundary_point(output, point_id):
    """The point of the input boundary that a stage 1-3 point's LoopId and BoundaryParameter
    name (stage 1's chords and stage 2's points on them lie beside it, on faceted arcs)."""
    fields = output.GetFieldData()
    points, offsets = fields.GetArray("InputLoopPoints"), fields.GetArray("InputLoopOffsets")
    loop = output.GetPointData().GetArray("LoopId").GetValue(point_id)
    s = output.GetPointData().GetArray("BoundaryParameter").GetValue(point_id)
    loop_points = [points.GetTuple3(k) for k in range(int(offsets.GetValue(loop)), int(offsets.GetValue(loop + 1)))]
    for a, b in zip(loop_points, loop_points[1:] + loop_points[:1]):
        length = math.dist(a, b)
        if s <= length:
            return [a[k] + s / length * (b[k] - a[k]) for k in range(3)]
        s -= length
    return loop_points[0]


class UserArrays(unittest.TestCase):
    def assertTemperature(self, output, point_id, what):
        value = output.GetPointData().GetArray("Temperature").GetValue(point_id)
        on_input = output.GetPointData().GetArray("BoundaryParameter") is not None
        expected = temperature(input_boundary_point(output, point_id) if on_input else output.GetPoint(point_id))
        self.assertLessEqual(abs(value - expected), RELATIVE * abs(expected),
                             "%s: point %d has Temperature %r, not %r" % (what, point_id, value, expected))

    def assertNoValue(self, output, point_id, what):
        self.assertTrue(math.isnan(output.GetPointData().GetArray("Temperature").GetValue(point_id)),
                        "%s: point %d off the boundary has a Temperature" % (what, point_id))
        self.assertEqual(output.GetPointData().GetArray("NodeTag").GetValue(point_id), 0)

    def check_points(self, output, on_boundary, what):
        """Temperature exact and NodeTag 3 on the boundary points, no value elsewhere; the
        arrays keep their type and components; the pipeline's VertexKind wins; no Label."""
        data = output.GetPointData()
        self.assertEqual(data.GetArray("Temperature").GetDataTypeAsString(), "double")
        self.assertEqual(data.GetArray("Velocity").GetDataTypeAsString(), "float")
        self.assertEqual(data.GetArray("Velocity").GetNumberOfComponents(), 3)
        self.assertEqual(data.GetArray("NodeTag").GetDataTypeAsString(), "int")
        self.assertEqual(data.GetArray("VertexKind").GetDataTypeAsString(), "unsigned char")
        self.assertIsNone(data.GetAbstractArray("Label"))
        boundary_count = 0
        for i in range(output.GetNumberOfPoints()):
            if on_boundary(i):
                boundary_count += 1
                self.assertTemperature(output, i, what)
                self.assertEqual(data.GetArray("NodeTag").GetValue(i), 3)
                velocity = data.GetArray("Velocity").GetTuple3(i)
                self.assertAlmostEqual(2 * velocity[0] + 100, data.GetArray("Temperature").GetValue(i),
                                       delta=1e-4 * (1 + abs(velocity[0])))
                self.assertEqual(velocity[2], 1.0)
            else:
                self.assertNoValue(output, i, what)
        self.assertGreater(boundary_count, 0)

    def check_chain(self, outputs):
        """Every stage's points, and the cells where a face's MaterialId belongs."""
        marker, diagram, partition, mesh = outputs
        for output, what in ((marker, "stage 1"), (diagram, "stage 2"), (partition, "stage 3")):
            parameters = output.GetPointData().GetArray("BoundaryParameter")
            self.check_points(output, lambda i: parameters.GetValue(i) >= 0.0, what)
        on_boundary = mesh.GetPointData().GetArray("OnBoundary")
        self.check_points(mesh, lambda i: on_boundary.GetValue(i) == 1, "stage 4")
        # Virtual faces and quads: their face's MaterialId; split lines and bridges none.
        for output in (partition, mesh):
            materials = output.GetCellData().GetArray("MaterialId")
            first_polygon = output.GetNumberOfVerts() + output.GetNumberOfLines()
            for c in range(first_polygon, output.GetNumberOfCells()):
                expected = self.materials[output.GetCellData().GetArray("FaceId").GetValue(c)]
                self.assertEqual(materials.GetValue(c), expected, "cell %d" % c)
            for c in range(first_polygon if output is partition else 0):
                self.assertEqual(materials.GetValue(c), 0, "virtual edge %d" % c)

    def check_boundary_edges(self, faces, mesh):
        """Each boundary edge of the mesh: a line of two boundary nodes, with the BoundaryTag
        of the input edge under it (on a faceted arc, of the cell nearest its middle)."""
        on_boundary = mesh.GetPointData().GetArray("OnBoundary")
        tags = mesh.GetCellData().GetArray("BoundaryTag")
        for c in range(mesh.GetNumberOfLines()):
            a, b = cell_ids(mesh, c)
            self.assertEqual((on_boundary.GetValue(a), on_boundary.GetValue(b)), (1, 1))
            middle = [(x + y) / 2 for x, y in zip(mesh.GetPoint(a), mesh.GetPoint(b))]
            self.assertEqual(tags.GetValue(c), nearest_cell_tag(faces, middle), "boundary edge %d at %r" % (c, middle))
        # Every boundary node starts one boundary edge.
        self.assertEqual(mesh.GetNumberOfLines(), sum(on_boundary.GetValue(i) for i in range(mesh.GetNumberOfPoints())))

    def test_plate_edge_by_edge(self):
        faces = edge_by_edge(read("plate_two_slots"), 100)
        self.materials = {0: MATERIAL}
        outputs, errors, warnings = run(faces, 5.0)
        self.assertEqual(errors, [])
        self.assertEqual(len(warnings), 1, warnings)
        self.assertIn("Not carried to the outputs: the point arrays VertexKind (named as the pipeline's own), "
                      "Label (vtkStringArray, not numbers).", warnings[0])
        marker, diagram, partition, mesh = outputs
        self.check_chain(outputs)
        # The loops join cells of other tags: no BoundaryTag on them, the MaterialId they agree on.
        for output in (marker, diagram):
            kinds = output.GetCellData().GetArray("EdgeKind")
            for c in range(output.GetNumberOfVerts(), output.GetNumberOfCells()):
                if kinds is None or kinds.GetValue(c) == 0:
                    self.assertEqual(output.GetCellData().GetArray("BoundaryTag").GetValue(c), 0)
                    self.assertEqual(output.GetCellData().GetArray("MaterialId").GetValue(c), MATERIAL)
        self.check_boundary_edges(faces, mesh)

    def test_faceted_hole(self):
        # One tag per loop (the outer rectangle 1, the circle 2): the loops carry theirs.
        faces = per_loop(read("plate_circle_hole"), [1, 2], MATERIAL)
        self.materials = {0: MATERIAL}
        outputs, errors, warnings = run(faces, 5.0)
        self.assertEqual(errors, [])
        self.check_chain(outputs)
        self.check_boundary_edges(faces, outputs[3])
        marker = outputs[0]
        tags = marker.GetCellData().GetArray("BoundaryTag")
        loop_ids = marker.GetCellData().GetArray("LoopId")
        for c in range(marker.GetNumberOfVerts(), marker.GetNumberOfCells()):
            self.assertEqual(tags.GetValue(c), [1, 2][loop_ids.GetValue(c)])

    def test_two_faces_one_a_polygon(self):
        # plate_two_slots (FaceId 0, MaterialId 7) and an L beside it as a polygon cell
        # (FaceId 1, MaterialId 9).
        plate = per_loop(read("plate_two_slots"), [1, 2, 3], MATERIAL)
        l_shape = per_loop(shifted(read("l_shape"), 200.0), [4], 9, polygon=True)
        faces = appended(plate, l_shape)
        self.materials = {0: MATERIAL, 1: 9}
        outputs, errors, warnings = run(faces, 5.0)
        self.assertEqual(errors, [])
        self.check_chain(outputs)
        mesh = outputs[3]
        self.check_boundary_edges(faces, mesh)
        # The one-step filter gives the chain's mesh, arrays and all.
        one_step = vtkSubmapMesh()
        one_step.SetInputData(faces)
        one_step.SetElementSize(5.0)
        one_step.SetOutputBoundaryEdges(True)
        # Its stage 1 warns of VertexKind and Label, not through the one-step filter.
        vtkObject.GlobalWarningDisplayOff()
        one_step.Update()
        vtkObject.GlobalWarningDisplayOn()
        result = one_step.GetOutput()
        self.assertEqual(result.GetNumberOfCells(), mesh.GetNumberOfCells())
        for name in ("Temperature", "Velocity", "NodeTag"):
            a, b = result.GetPointData().GetArray(name), mesh.GetPointData().GetArray(name)
            for i in range(mesh.GetNumberOfPoints()):
                self.assertEqual(str(a.GetTuple(i)), str(b.GetTuple(i)))
        for name in ("BoundaryTag", "MaterialId"):
            a, b = result.GetCellData().GetArray(name), mesh.GetCellData().GetArray(name)
            self.assertEqual([a.GetValue(c) for c in range(mesh.GetNumberOfCells())],
                             [b.GetValue(c) for c in range(mesh.GetNumberOfCells())])

    def test_threads(self):
        # Faces meshed on one thread or three: the same arrays.
        faces = appended(per_loop(read("plate_two_slots"), [1, 2, 3], MATERIAL),
                         per_loop(shifted(read("l_shape"), 200.0), [4], 9, polygon=True))
        meshes = []
        vtkObject.GlobalWarningDisplayOff()
        for threads in (1, 3):
            one_step = vtkSubmapMesh()
            one_step.SetInputData(faces)
            one_step.SetElementSize(5.0)
            one_step.SetOutputBoundaryEdges(True)
            one_step.SetNumberOfThreads(threads)
            one_step.Update()
            meshes.append(one_step.GetOutput())
        vtkObject.GlobalWarningDisplayOn()
        for data in (lambda mesh: mesh.GetPointData(), lambda mesh: mesh.GetCellData()):
            for name in ("Temperature", "Velocity", "NodeTag", "BoundaryTag", "MaterialId"):
                arrays = [data(mesh).GetArray(name) for mesh in meshes]
                if arrays[0] is None:
                    continue
                self.assertEqual([str(arrays[0].GetTuple(i)) for i in range(arrays[0].GetNumberOfTuples())],
                                 [str(arrays[1].GetTuple(i)) for i in range(arrays[1].GetNumberOfTuples())], name)

    def test_geometry_unchanged(self):
        # The arrays change no point and no cell: the mesh of the bare face is the same.
        bare = read("plate_two_slots")
        with_arrays = per_loop(bare, [1, 2, 3], MATERIAL)
        plain, _, _ = run(bare, 5.0, boundary_edges=False)
        carried, _, _ = run(with_arrays, 5.0, boundary_edges=False)
        for a, b in zip(plain, carried):
            self.assertEqual(a.GetNumberOfPoints(), b.GetNumberOfPoints())
            self.assertEqual([a.GetPoint(i) for i in range(a.GetNumberOfPoints())],
                             [b.GetPoint(i) for i in range(b.GetNumberOfPoints())])
            self.assertEqual([cell_ids(a, c) for c in range(a.GetNumberOfCells())],
                             [cell_ids(b, c) for c in range(b.GetNumberOfCells())])
        # Without the option the mesh has quads only.
        self.assertEqual(carried[3].GetNumberOfLines(), 0)

    def test_stage_output_as_input(self):
        # Stage 1's output fed to stage 1 again, without its Temperature: its records, which
        # VTK passes on in the field data, give way to the new ones (none of Temperature, and
        # no error), and the warning names the pipeline's arrays it leaves out.
        first, _, _ = run(per_loop(read("plate_two_slots"), [1, 2, 3], MATERIAL), 5.0)
        marked = vtkPolyData()
        marked.DeepCopy(first[0])
        marked.GetPointData().RemoveArray("Temperature")
        again = vtkConcavityMarker()
        again.SetInputData(marked)
        again.SetElementSize(5.0)
        errors, warnings = ErrorLog(again), ErrorLog(again, event="WarningEvent")
        again.Update()
        self.assertEqual(errors.messages, [])
        self.assertIn("the point arrays VertexKind, InteriorAngle, LoopId, FaceId, BoundaryParameter (named as the "
                      "pipeline's own)", warnings.messages[0])
        output = again.GetOutput()
        self.assertIsNone(output.GetFieldData().GetArray("InputPointTemperature"))
        self.assertIsNone(output.GetPointData().GetArray("Temperature"))
        self.assertEqual(output.GetFieldData().GetArray("InputPointNodeTag").GetNumberOfTuples(),
                         output.GetFieldData().GetArray("InputLoopPoints").GetNumberOfTuples())
        self.assertEqual(output.GetCellData().GetArray("MaterialId").GetValue(output.GetNumberOfCells() - 1), MATERIAL)


if __name__ == "__main__":
    unittest.main()
