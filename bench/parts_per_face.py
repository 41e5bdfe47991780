# SPDX-License-Identifier: GPL-3.0-or-later
"""Parts per bundled face: the notch diagram against the dent diagram (paper 4.2), at
faces.json's element size. Prints a Markdown table.

Usage: PYTHONPATH=<build>/python pvpython bench/parts_per_face.py [Data dir]"""
import json
import os
import sys

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from artgallerysubmap import vtkConcavityMarker, vtkNotchDiagramBuilder

data = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "Data")
faces = json.load(open(os.path.join(data, "faces.json")))


def diagram(name, element_size, diagram_type):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(os.path.join(data, name + ".vtp"))
    marker = vtkConcavityMarker()
    marker.SetInputConnection(reader.GetOutputPort())
    marker.SetElementSize(element_size)
    builder = vtkNotchDiagramBuilder()
    builder.SetInputConnection(marker.GetOutputPort())
    builder.SetDiagramType(diagram_type)
    builder.Update()
    fields = builder.GetOutput().GetFieldData()
    return {key: int(fields.GetArray(key).GetValue(0)) for key in ("ReflexCount", "SplitLineCount", "PartCount")}


print("| face | element size | reflex r | notch lines | notch parts | dent lines | dent parts | r/2+1 .. r+1 | faces.json |")
print("|---|---:|---:|---:|---:|---:|---:|---|---|")
for face in faces:
    notch = diagram(face["name"], face["element_size"], vtkNotchDiagramBuilder.NOTCH)
    dent = diagram(face["name"], face["element_size"], vtkNotchDiagramBuilder.DENT)
    r = notch["ReflexCount"]
    expected = face["expected_virtual_faces"]
    print("| %s | %g | %d | %d | %d | %d | %d | %g .. %d | %s |" % (
        face["name"], face["element_size"], r, notch["SplitLineCount"], notch["PartCount"],
        dent["SplitLineCount"], dent["PartCount"], r / 2 + 1, r + 1,
        "%d .. %d" % tuple(expected) if expected else "-"))
