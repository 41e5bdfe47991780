# SPDX-License-Identifier: GPL-3.0-or-later
"""What carrying the input's own arrays costs: the four stages on a rectilinear skyline
(Testing/Python/agstest.py's), bare, with a double point array (Temperature) and an int cell
array (MaterialId), and with those and the mesh's boundary edges as line cells. Prints each
stage's CPU seconds (one thread in stages 2 and 4, the best of the repeats: CPU time, as the
machine is shared) and the total.

Usage: pvpython bench/user_arrays.py [vertices] [repeats]   (PYTHONPATH=build/python, AGS_DATA=Data)"""
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Testing", "Python"))

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import vtkIntArray

from agstest import skyline
from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapTFIMesher, vtkVirtualFacePartitioner


def with_arrays(face):
    """The face with Temperature = 2x + 100 at its points and MaterialId 7 on its cells."""
    result = face.NewInstance()
    result.ShallowCopy(face)
    x = numpy.array([face.GetPoint(i)[0] for i in range(face.GetNumberOfPoints())])
    temperature = numpy_to_vtk(2.0 * x + 100.0, deep=1)
    temperature.SetName("Temperature")
    result.GetPointData().AddArray(temperature)
    material = vtkIntArray()
    material.SetName("MaterialId")
    material.SetNumberOfTuples(face.GetNumberOfCells())
    material.Fill(7)
    result.GetCellData().AddArray(material)
    return result


def stage_seconds(face, repeats, boundary_edges):
    stages = [vtkConcavityMarker(), vtkNotchDiagramBuilder(), vtkVirtualFacePartitioner(), vtkSubmapTFIMesher()]
    stages[0].SetInputData(face)
    stages[0].SetElementSize(1.0)
    for before, after in zip(stages, stages[1:]):
        after.SetInputConnection(before.GetOutputPort())
    stages[1].SetNumberOfThreads(1)
    stages[3].SetNumberOfThreads(1)
    stages[3].SetOutputBoundaryEdges(boundary_edges)
    best = [float("inf")] * len(stages)
    for _ in range(repeats):
        for k, stage in enumerate(stages):
            stage.Modified()
            start = time.process_time()
            stage.Update()
            best[k] = min(best[k], time.process_time() - start)
    return best, stages[3].GetOutput()


def main():
    vertices = int(sys.argv[1]) if len(sys.argv) > 1 else 100000
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    bare = skyline(vertices)
    carried = with_arrays(bare)
    print("| run | stage 1 | stage 2 | stage 3 | stage 4 | total | mesh |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for label, face, edges in (("bare", bare, False), ("Temperature, MaterialId", carried, False),
                               ("the same, OutputBoundaryEdges", carried, True), ("bare, again", bare, False)):
        seconds, mesh = stage_seconds(face, repeats, edges)
        print("| %s | %s | %.3f | %d points, %d quads, %d lines |" % (
            label, " | ".join("%.3f" % s for s in seconds), sum(seconds), mesh.GetNumberOfPoints(),
            mesh.GetNumberOfPolys(), mesh.GetNumberOfLines()))


if __name__ == "__main__":
    main()
