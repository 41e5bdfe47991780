# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvpython tests share: the bundled faces, moving them around, catching errors.

AGS_DATA names the project's Data/ folder."""
import json
import math
import os

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.util.vtkConstants import VTK_DOUBLE
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner

DATA = os.environ["AGS_DATA"]
FACES = json.load(open(os.path.join(DATA, "faces.json")))


def read(name):
    """The bundled face Data/<name>.vtp."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name + ".vtp"))
    reader.Update()
    return reader.GetOutput()


def faces_apart(names):
    """The bundled faces `names`, 1000 apart along x: faces of their own, not one."""
    faces = []
    for k, name in enumerate(names):
        face = read(name)
        # A .pvtp says Float64: a piece of another type would be read wrong.
        points = face.GetPoints()
        if points.GetDataType() != VTK_DOUBLE:
            raise ValueError(name + ".vtp has no double points")
        for p in range(points.GetNumberOfPoints()):
            x, y, z = points.GetPoint(p)
            points.SetPoint(p, x + 1000.0 * k, y, z)
        faces.append(face)
    return faces


def write_pieces(folder, pieces):
    """The polydatas as the pieces of `folder`/pieces.pvtp (double points); returns its path."""
    os.makedirs(folder, exist_ok=True)
    names = []
    for k, piece in enumerate(pieces):
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(piece)
        names.append("piece_%d.vtp" % k)
        writer.SetFileName(os.path.join(folder, names[-1]))
        writer.Write()
    path = os.path.join(folder, "pieces.pvtp")
    with open(path, "w") as out:
        out.write('<VTKFile type="PPolyData" version="1.0" byte_order="LittleEndian">\n'
                  '  <PPolyData GhostLevel="0">\n    <PPoints><PDataArray type="Float64" '
                  'NumberOfComponents="3"/></PPoints>\n' +
                  "".join('    <Piece Source="%s"/>\n' % name for name in names) +
                  "  </PPolyData>\n</VTKFile>\n")
    return path


def cells_of(polydata, cells):
    """The polydata's line cells `cells`, alone, with the points they use (in double) and
    their cell data."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    new_id = {}
    lines = vtkCellArray()
    out = vtkPolyData()
    out.GetCellData().CopyAllocate(polydata.GetCellData())
    for cell in cells:
        ids = polydata.GetCell(cell).GetPointIds()
        line = []
        for k in range(ids.GetNumberOfIds()):
            old = ids.GetId(k)
            if old not in new_id:
                new_id[old] = points.InsertNextPoint(polydata.GetPoint(old))
            line.append(new_id[old])
        out.GetCellData().CopyData(polydata.GetCellData(), cell, lines.InsertNextCell(len(line), line))
    out.SetPoints(points)
    out.SetLines(lines)
    return out


def transformed(polydata, transform):
    """A copy of the polydata moved by the vtkTransform."""
    flt = vtkTransformPolyDataFilter()
    flt.SetInputData(polydata)
    flt.SetTransform(transform)
    flt.SetOutputPointsPrecision(1)  # double: far from the origin, floats are not planar
    flt.Update()
    return flt.GetOutput()


def stages(polydata, element_size, diagram_type=vtkNotchDiagramBuilder.NOTCH, verify_every_pair=False):
    """Stages 1 to 3 on a face: the outputs of the marker, the diagram and the partition
    (checked by the partitioner, with the pairwise overlap test on every pair if asked)."""
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    diagram = vtkNotchDiagramBuilder()
    diagram.SetDiagramType(diagram_type)
    diagram.SetInputConnection(marker.GetOutputPort())
    partition = vtkVirtualFacePartitioner()
    partition.SetInputConnection(diagram.GetOutputPort())
    partition.SetVerifyEveryPair(verify_every_pair)
    partition.Update()
    return marker.GetOutput(), diagram.GetOutput(), partition.GetOutput()


class ErrorLog:
    """Collects the error messages (or, with event="WarningEvent", the warnings) of the
    algorithms it observes, without VTK's "ERROR: In file, line" preamble (which would fail
    the test in ctest's log)."""

    def __init__(self, *algorithms, event="ErrorEvent"):
        self.messages = []
        for algorithm in algorithms:
            algorithm.AddObserver(event, self.record)

    @calldata_type(VTK_STRING)
    def record(self, caller, event, message):
        self.messages.append(message.split("): ", 1)[-1].strip())


def interior_angle(previous, here, following):
    """Degrees, counter-clockwise from the next point round to the previous one."""
    a = math.atan2(following[1] - here[1], following[0] - here[0])
    b = math.atan2(previous[1] - here[1], previous[0] - here[0])
    return math.degrees(b - a) % 360.0


def polygons(polydata):
    """The point ids of each polygon cell."""
    result, cells, ids = [], polydata.GetPolys(), vtkIdList()
    cells.InitTraversal()
    while cells.GetNextCell(ids):
        result.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return result


def is_rectangle(polydata, polygon, tolerance=1e-6):
    """Whether every corner of the polygon (point ids) turns by 0 or 90 degrees."""
    points = [polydata.GetPoint(i) for i in polygon]
    angles = [interior_angle(points[k - 1], points[k], points[(k + 1) % len(points)]) for k in range(len(points))]
    return all(min(abs(a - 90.0), abs(a - 180.0)) < tolerance for a in angles)


def clockwise_circle(cx, cy, radius, sides=24):
    """A round hole: the regular polygon of `sides` around (cx, cy), clockwise."""
    turns = [-2 * math.pi * k / sides for k in range(sides)]
    return [(cx + radius * math.cos(a), cy + radius * math.sin(a)) for a in turns]


def skyline(vertex_count, seed=1):
    """A rectilinear skyline of about `vertex_count` vertices as one closed polyline, as
    bench/Skyline.h makes them: unit-width bars of random heights 1-9 on a common base, each
    bar's height other than its neighbour's, so that about half the vertices are reflex."""
    import numpy
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

    bars = max(1, (vertex_count - 1) // 2)
    random = numpy.random.default_rng(seed)
    heights = random.integers(1, 10, bars)
    for i in range(1, bars):
        while heights[i] == heights[i - 1]:
            heights[i] = random.integers(1, 10)
    # The base from left to right, then each bar's top right and top left, right to left.
    xy = [(0.0, 0.0), (float(bars), 0.0)]
    for i in range(bars - 1, -1, -1):
        xy += [(i + 1.0, float(heights[i])), (float(i), float(heights[i]))]
    coordinates = numpy.zeros((len(xy), 3))
    coordinates[:, :2] = xy
    points = vtkPoints()
    points.SetData(numpy_to_vtk(coordinates, deep=1))
    ids = numpy.append(numpy.arange(len(xy), dtype=numpy.int64), 0)
    lines = vtkCellArray()
    lines.SetData(numpy_to_vtkIdTypeArray(numpy.array([0, len(ids)], dtype=numpy.int64), deep=1),
                  numpy_to_vtkIdTypeArray(ids, deep=1))
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.SetLines(lines)
    return polydata
