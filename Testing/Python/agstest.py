# SPDX-License-Identifier: GPL-3.0-or-later
"""What the pvpython tests share: the bundled faces and moving them around.

AGS_DATA names the project's Data/ folder."""
import json
import os

from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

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
