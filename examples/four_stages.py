# SPDX-License-Identifier: GPL-3.0-or-later
"""The four stages side by side: one layout of four linked views (the marked boundary, the
notch diagram, the virtual faces, the quad mesh) of a bundled face, saved as a ParaView
state file and a screenshot. The state is examples/four_stages.pvsm; load it in the GUI
with File > Load State (plugin loaded first; "Search files under specified directory":
the project's Data/), or in pvpython with
LoadState('examples/four_stages.pvsm', data_directory='Data').

Usage: pvpython examples/four_stages.py [FACE.vtp] [ELEMENT_SIZE] [STATE.pvsm] [SCREENSHOT.png]
       [--plugin PLUGIN.so]"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from export_mesh import DEFAULT_PLUGIN  # noqa: E402

#: What each view shows: its title, then the array it is coloured by.
STAGES = [("Concavity Marker", ("POINTS", "VertexKind")), ("Notch Diagram Builder", ("CELLS", "EdgeKind")),
          ("Virtual Face Partitioner", ("CELLS", "VirtualFaceColor")), ("Submap TFI Mesher", ("CELLS", "VirtualFaceColor"))]


def build_layout(face_file, element_size, plugin):
    """The pipeline and the layout of four views; returns the layout."""
    from paraview import simple
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    face = simple.XMLPolyDataReader(registrationName=os.path.basename(face_file), FileName=[face_file])
    marker = simple.ConcavityMarker(registrationName="Stage 1", Input=face, ElementSize=element_size)
    diagram = simple.NotchDiagramBuilder(registrationName="Stage 2", Input=marker)
    partition = simple.VirtualFacePartitioner(registrationName="Stage 3", Input=diagram)
    mesh = simple.SubmapTFIMesher(registrationName="Stage 4", Input=partition)
    layout = simple.CreateLayout("Four stages")
    layout.SplitHorizontal(0, 0.5)
    layout.SplitVertical(1, 0.5)
    layout.SplitVertical(2, 0.5)
    # Concave virtual faces (a fillet's bend kept) are drawn triangulated: OpenGL fans a
    # polygon from its first point, which is right only for convex ones.
    shown = (marker, diagram, simple.Triangulate(Input=partition), mesh)
    for cell, source, (title, colouring) in zip((3, 5, 4, 6), shown, STAGES):
        view = simple.CreateView("RenderView")
        simple.AssignViewToLayout(view=view, layout=layout, hint=cell)
        view.OrientationAxesVisibility = 0
        view.CameraParallelProjection = 1
        display = simple.Show(source, view)
        simple.ColorBy(display, colouring)
        if source is mesh:
            display.SetRepresentationType("Surface With Edges")
        if source is marker:
            display.PointSize = 8
            display.RenderPointsAsSpheres = 1
        simple.Show(simple.Text(registrationName=title, Text=title), view)
        simple.ResetCamera(view)
    return layout


def close(layout):
    """Deletes the views and the layout: left to the interpreter's exit, their GLX contexts
    go in an order that Xvfb's GLX refuses (GLXBadContext)."""
    from paraview import simple
    for view in simple.GetViewsInLayout(layout):
        simple.Delete(view)
    simple.RemoveLayout(layout)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("face", nargs="?", default=os.path.join(ROOT, "Data", "bracket_fillet.vtp"))
    parser.add_argument("element_size", nargs="?", type=float, default=4.0)
    parser.add_argument("state", nargs="?", default=os.path.join(HERE, "four_stages.pvsm"))
    parser.add_argument("screenshot", nargs="?", default=os.path.join(ROOT, "build", "output", "four_stages.png"))
    parser.add_argument("--plugin", default=os.environ.get("AGS_PLUGIN", DEFAULT_PLUGIN))
    args = parser.parse_args()
    from paraview import simple
    layout = build_layout(os.path.abspath(args.face), args.element_size, args.plugin)
    simple.SaveState(args.state)
    os.makedirs(os.path.dirname(os.path.abspath(args.screenshot)), exist_ok=True)
    simple.SaveScreenshot(args.screenshot, layout, ImageResolution=[1200, 900])
    close(layout)
    print("wrote %s and %s" % (args.state, args.screenshot))
    return 0


if __name__ == "__main__":
    sys.exit(main())
