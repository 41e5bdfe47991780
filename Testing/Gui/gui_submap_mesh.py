# SPDX-License-Identifier: GPL-3.0-or-later
# Run by the ParaView application at start-up (run_gui.sh): Submap Mesh on a bundled face,
# as the Filters > Art Gallery Submap > Submap Mesh entry creates it (the plugin auto-loaded
# from PV_PLUGIN_PATH), shown in the GUI's render view, whose screenshot is saved.
import os

from paraview.simple import (GetActiveViewOrCreate, ResetCamera, SaveScreenshot, SetActiveSource, Show,
                             SubmapMesh, XMLPolyDataReader)

face = XMLPolyDataReader(FileName=[os.path.join(os.environ["AGS_DATA"], "bracket_fillet.vtp")])
mesh = SubmapMesh(Input=face, ElementSize=4.0)
SetActiveSource(mesh)
view = GetActiveViewOrCreate("RenderView")
view.OrientationAxesVisibility = 0
display = Show(mesh, view)
display.SetRepresentationType("Surface With Edges")
ResetCamera(view)
SaveScreenshot(os.environ["AGS_SCREENSHOT"], view, ImageResolution=[800, 600])
open(os.environ["AGS_SCREENSHOT"] + ".done", "w").close()
