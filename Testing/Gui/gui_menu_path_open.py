# SPDX-License-Identifier: GPL-3.0-or-later
# Run by the ParaView application at start-up, before gui_menu_path.xml plays: a bundled face
# opened and selected, as a user opens one, for the Filters menu to apply Submap Mesh to.
import os

from paraview.simple import GetActiveViewOrCreate, SetActiveSource, XMLPolyDataReader

face = XMLPolyDataReader(FileName=[os.path.join(os.environ["AGS_DATA"], "l_shape.vtp")])
SetActiveSource(face)
GetActiveViewOrCreate("RenderView").OrientationAxesVisibility = 0
