# SPDX-License-Identifier: GPL-3.0-or-later
"""The built plugin in paraview.simple: load it, apply "Concavity Marker" to a bundled face,
check the arrays with servermanager.Fetch and compare a screenshot with a baseline.

Environment: AGS_PLUGIN (the plugin .so), AGS_DATA (Data/), AGS_BASELINE (Data/Baseline/),
AGS_TEMP (a writable folder). Needs an X display (run under xvfb-run).
"""
import os
import sys

from paraview import servermanager
from paraview.simple import (ColorBy, Delete, GetActiveViewOrCreate, GetColorTransferFunction, LoadPlugin,
                             MeshQuality, Render, ResetCamera, SaveScreenshot, Show, XMLPolyDataReader)

PLUGIN = os.environ["AGS_PLUGIN"]
DATA = os.environ["AGS_DATA"]
BASELINE = os.path.join(os.environ["AGS_BASELINE"], "paraview_ConcavityMarker_plate_two_slots.png")
TEMP = os.environ["AGS_TEMP"]
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Gui"))
from compare_images import mismatch  # noqa: E402
passes = []
failures = []


def check(condition, message):
    print(("ok   " if condition else "FAIL ") + message)
    (passes if condition else failures).append(message)


LoadPlugin(PLUGIN, remote=False, ns=globals())
check("ConcavityMarker" in globals(), "the plugin defines ConcavityMarker()")

prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "ConcavityMarker")
menu = prototype.GetHints().FindNestedElementByName("ShowInMenu")
check(menu is not None and menu.GetAttribute("category") == "Art Gallery Submap",
      'the filter is in the "Art Gallery Submap" menu category')

face = XMLPolyDataReader(FileName=[os.path.join(DATA, "plate_two_slots.vtp")])
marker = ConcavityMarker(Input=face)  # noqa: F821 (defined by LoadPlugin)
marker.ElementSize = 5.0
check(abs(marker.DetectionSizeFactor - 0.7) < 1e-12 and abs(marker.AngleTolerance - 60) < 1e-12,
      "defaults DetectionSizeFactor 0.7 and AngleTolerance 60")
marker.UpdatePipeline()

data = servermanager.Fetch(marker)
points = data.GetPointData()
for name in ("VertexKind", "InteriorAngle", "LoopId", "FaceId"):
    check(points.GetArray(name) is not None, "point array " + name)
kinds = points.GetArray("VertexKind")
reflex = sum(1 for i in range(kinds.GetNumberOfTuples()) if kinds.GetValue(i) == 2)
check(reflex == 8, "8 reflex vertices on plate_two_slots (got %d)" % reflex)
check(data.GetFieldData().GetArray("ReflexCount").GetValue(0) == 8, "field data ReflexCount = 8")
check(data.GetFieldData().GetArray("ElementSize").GetValue(0) == 5.0, "field data ElementSize = 5")
check(data.GetNumberOfLines() == 3, "three closed loops")

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [600, 400]
view.OrientationAxesVisibility = 0
view.Background = [1, 1, 1]
try:
    view.UseColorPaletteForBackground = 0
except AttributeError:
    pass
display = Show(marker, view)
check(display.ColorArrayName[1] == "VertexKind", "the default display colours by VertexKind")
ColorBy(display, ("POINTS", "VertexKind"))
display.PointSize = 9
display.RenderPointsAsSpheres = 1
display.LineWidth = 2
view.CameraParallelProjection = 1
ResetCamera(view)
Render(view)
screenshot = os.path.join(TEMP, "paraview_ConcavityMarker_plate_two_slots.png")
SaveScreenshot(screenshot, view, ImageResolution=[600, 400])

why = mismatch(screenshot, BASELINE)
check(why is None, "screenshot matches the baseline" + ("" if why is None else ": " + why))

# Stage 2 on the same face: the menu, the diagram's counts, the default colouring.
prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "NotchDiagramBuilder")
menu = prototype.GetHints().FindNestedElementByName("ShowInMenu")
check(menu is not None and menu.GetAttribute("category") == "Art Gallery Submap",
      'the Notch Diagram Builder is in the "Art Gallery Submap" menu category')
diagram = NotchDiagramBuilder(Input=marker)  # noqa: F821 (defined by LoadPlugin)
diagram.UpdatePipeline()
lines = diagram.FieldData["SplitLineCount"].GetRange()[0]
check(lines >= 4, "split lines from the 8 reflex vertices of plate_two_slots (got %d)" % lines)
diagram_display = Show(diagram, view)
check(diagram_display.ColorArrayName[1] == "EdgeKind", "the diagram's default display colours by EdgeKind")
diagram.DiagramType = "Dent"
diagram.UpdatePipeline()
check(diagram.FieldData["PartCount"].GetRange()[0] > 1, "the dent diagram through paraview.simple")

# Stage 3: the partition is shown as surfaces with edges, coloured by VirtualFaceColor (a few
# colours, neighbours differing) with the categorical colour map the plugin registers when
# it loads; VirtualFaceId gets one too, for a user who colours by it.
diagram.DiagramType = "Notch"
partition = VirtualFacePartitioner(Input=diagram)  # noqa: F821 (defined by LoadPlugin)
partition_display = Show(partition, view)
check(partition_display.Representation == "Surface With Edges", "the partition is shown with its edges")
check(partition_display.ColorArrayName[1] == "VirtualFaceColor", "the partition is coloured by VirtualFaceColor")
lut = partition_display.LookupTable
check(lut.InterpretValuesAsCategories == 1, "the VirtualFaceColor colour map is categorical")
check(len(lut.Annotations) == 2 * 8 and len(lut.IndexedColors) == 3 * 8,
      "the categorical colour map has a colour for each of 8 values")
check(list(lut.IndexedColors[0:3]) != list(lut.IndexedColors[3:6]), "neighbouring values get different colours")
colors = partition.CellData["VirtualFaceColor"].GetRange()
check(colors[0] == 0 and colors[1] <= 5, "the partition takes at most 6 colours (got %g .. %g)" % tuple(colors))
id_lut = GetColorTransferFunction("VirtualFaceId")
check(id_lut.InterpretValuesAsCategories == 1 and len(id_lut.Annotations) == 2 * 256,
      "VirtualFaceId's colour map is categorical, a colour for each of the first 256 virtual faces")

# Stage 4: the quad mesh, shown the same way, with its quality summary in field data; it
# goes into ParaView's Mesh Quality filter as it is.
mesh = SubmapTFIMesher(Input=partition)  # noqa: F821 (defined by LoadPlugin)
mesh.UpdatePipeline()
check(mesh.FieldData["QuadCount"].GetRange()[0] == 228, "the mesh of plate_two_slots has 228 quads")
check(mesh.FieldData["OrthogonalQuadPercent"].GetRange()[0] == 100.0, "plate_two_slots' quads are all right-angled")
mesh_display = Show(mesh, view)
check(mesh_display.Representation == "Surface With Edges", "the mesh is shown with its edges")
check(mesh_display.ColorArrayName[1] == "VirtualFaceColor", "the mesh is coloured by VirtualFaceColor")
quality = MeshQuality(Input=mesh, QuadQualityMeasure="Scaled Jacobian")
quality.UpdatePipeline()
check(abs(quality.CellData["Quality"].GetRange()[0] - 1.0) < 1e-12, "Mesh Quality reads the mesh: every scaled Jacobian 1")

# Release the view's OpenGL context before the interpreter exits: tearing it down at exit
# fails under Xvfb (GLXBadContext) and turns the exit code into 1.
Delete(view)
del view, display, diagram_display, partition_display, mesh_display
print("%d passed, %d failed" % (len(passes), len(failures)))
sys.exit(1 if failures else 0)
