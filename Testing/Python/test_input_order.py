# SPDX-License-Identifier: GPL-3.0-or-later
"""The Virtual Face Partitioner's result does not depend on the order of its input: the
notch diagram's points renumbered and its loops, split lines and bridges shuffled give the
same virtual faces (compared as point sets) on orthogonal, curved and multiloop faces.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/.
"""
import random
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog, polygons, read, stages
from artgallerysubmap import vtkVirtualFacePartitioner

FACES = (("ortho_mixed", 5.0), ("comb_6", 5.0), ("bracket_fillet", 4.0), ("plate_two_slots", 5.0),
         ("plate_circle_hole", 5.0), ("skyline_200", 10.0))


def cells_of(cell_array):
    result, ids = [], vtkIdList()
    cell_array.InitTraversal()
    while cell_array.GetNextCell(ids):
        result.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return result


def shuffled(diagram, seed):
    """The diagram with its points renumbered and its line cells in another order."""
    rng = random.Random(seed)
    count = diagram.GetNumberOfPoints()
    new_id = list(range(count))
    rng.shuffle(new_id)
    old_id = [0] * count
    for old, new in enumerate(new_id):
        old_id[new] = old
    out = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for new in range(count):
        points.InsertNextPoint(diagram.GetPoint(old_id[new]))
    out.SetPoints(points)
    for k in range(diagram.GetPointData().GetNumberOfArrays()):
        source = diagram.GetPointData().GetArray(k)
        array = source.NewInstance()
        array.SetName(source.GetName())
        array.SetNumberOfComponents(source.GetNumberOfComponents())
        for new in range(count):
            array.InsertNextTuple(source.GetTuple(old_id[new]))
        out.GetPointData().AddArray(array)
    verts = cells_of(diagram.GetVerts())
    lines = cells_of(diagram.GetLines())
    order = list(range(len(lines)))
    rng.shuffle(order)
    cell_order = list(range(len(verts))) + [len(verts) + i for i in order]
    for name, cells in (("verts", verts), ("lines", [lines[i] for i in order])):
        array = vtkCellArray()
        for cell in cells:
            array.InsertNextCell(len(cell), [new_id[i] for i in cell])
        (out.SetVerts if name == "verts" else out.SetLines)(array)
    for k in range(diagram.GetCellData().GetNumberOfArrays()):
        source = diagram.GetCellData().GetArray(k)
        array = source.NewInstance()
        array.SetName(source.GetName())
        array.SetNumberOfComponents(source.GetNumberOfComponents())
        for old in cell_order:
            array.InsertNextTuple(source.GetTuple(old))
        out.GetCellData().AddArray(array)
    out.GetFieldData().ShallowCopy(diagram.GetFieldData())
    return out


def virtual_faces(partition):
    """Each virtual face as the sorted tuple of its points' coordinates (rounded)."""
    return sorted(tuple(sorted(tuple(round(c, 9) for c in partition.GetPoint(i)) for i in polygon))
                  for polygon in polygons(partition))


class InputOrder(unittest.TestCase):
    def test_shuffled_diagrams_give_the_same_virtual_faces(self):
        for name, element_size in FACES:
            with self.subTest(face=name):
                _, diagram, partition = stages(read(name), element_size)
                expected = virtual_faces(partition)
                self.assertGreater(len(expected), 0)
                for seed in range(3):
                    again = vtkVirtualFacePartitioner()
                    errors = ErrorLog(again)
                    again.SetInputData(shuffled(diagram, seed))
                    again.Update()
                    self.assertEqual(errors.messages, [], "seed %d" % seed)
                    self.assertEqual(virtual_faces(again.GetOutput()), expected, "seed %d" % seed)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
