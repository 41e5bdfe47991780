# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvpython tests share: the bundled faces, moving them around, catching errors.

AGS_DATA names the project's Data/ folder."""
import json
import os

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner

DATA = os.environ["AGS_DATA"]
FACES = json.load(open(os.path.join(DATA, "faces.json")))


def read(name):
    """The bundled face Data/<name>.vtp."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(DATA, name + ".vtp"))
    reader.Update()
    return reader.GetOutput()


def transformed(polydata, transform):
    """A copy of the polydata moved by the vtkTransform."""
    flt = vtkTransformPolyDataFilter()
    flt.SetInputData(polydata)
    flt.SetTransform(transform)
    flt.Update()
    return flt.GetOutput()


def stages(polydata, element_size):
    """Stages 1 to 3 on a face: the outputs of the marker, the diagram and the partition."""
    marker = vtkConcavityMarker()
    marker.SetInputData(polydata)
    marker.SetElementSize(element_size)
    diagram = vtkNotchDiagramBuilder()
    diagram.SetInputConnection(marker.GetOutputPort())
    partition = vtkVirtualFacePartitioner()
    partition.SetInputConnection(diagram.GetOutputPort())
    partition.Update()
    return marker.GetOutput(), diagram.GetOutput(), partition.GetOutput()


class ErrorLog:
    """Collects the error messages of the algorithms it observes, without VTK's
    "ERROR: In file, line" preamble (which would fail the test in ctest's log)."""

    def __init__(self, *algorithms):
        self.messages = []
        for algorithm in algorithms:
            algorithm.AddObserver("ErrorEvent", self.record)

    @calldata_type(VTK_STRING)
    def record(self, caller, event, message):
        self.messages.append(message.split("): ", 1)[-1].strip())
