# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the four stages on a face through the plugin (Concavity Marker, Notch Diagram Builder,
Virtual Face Partitioner, Submap TFI Mesher), writes <name>_marked.vtp/.png,
<name>_diagram.vtp, <name>_partition.vtp/.png and the quad mesh <name>_mesh.vtu/.vtp/.png,
and prints the mesh's quality summary. scripts/docs_images.py draws the documentation's
pictures with the same functions.
Usage: pvpython run_face.py PLUGIN.so FACE.vtp ELEMENT_SIZE OUTPUT_DIR"""
import os
import sys

from paraview import simple

#: The screenshots' size in pixels.
RESOLUTION = [900, 600]
#: The mesh's quality summary, in the stage-4 field data's names.
SUMMARY = ("QuadCount", "MinScaledJacobian", "OrthogonalQuadPercent", "IrregularNodeCount", "IrregularNodePercent",
           "MapFaceCount", "PrimitiveFaceCount", "SmoothedCellCount")


def field_value(proxy, name):
    return proxy.FieldData[name].GetRange()[0]


def four_stages(face, element_size):
    """The four stages on the face's source, with their defaults; returns their proxies,
    updated."""
    marker = simple.ConcavityMarker(Input=face, ElementSize=element_size)
    diagram = simple.NotchDiagramBuilder(Input=marker)
    partition = simple.VirtualFacePartitioner(Input=diagram)
    mesh = simple.SubmapTFIMesher(Input=partition)
    mesh.UpdatePipeline()
    return marker, diagram, partition, mesh


def new_view(resolution=RESOLUTION):
    view = simple.CreateView("RenderView")
    view.ViewSize = resolution
    view.OrientationAxesVisibility = 0
    view.CameraParallelProjection = 1
    return view


def show_marked(marker, view):
    """Stage 1's nodes as spheres coloured by kind, with a legend."""
    display = simple.Show(marker, view)
    simple.ColorBy(display, ("POINTS", "VertexKind"))
    lut = simple.GetColorTransferFunction("VertexKind")
    lut.InterpretValuesAsCategories = 1
    lut.Annotations = ["0", "boundary node", "1", "corner", "2", "reflex", "3", "virtual reflex"]
    lut.IndexedColors = [0.6, 0.6, 0.6, 0.2, 0.4, 0.9, 0.9, 0.1, 0.1, 1.0, 0.6, 0.0]
    display.SetScalarBarVisibility(view, True)
    display.PointSize = 10
    display.RenderPointsAsSpheres = 1
    display.LineWidth = 2


def show_default(proxy, view):
    """As ParaView shows it by default (the partition and the mesh: coloured by
    VirtualFaceColor, the mesh as a surface with edges)."""
    simple.Show(proxy, view)


def screenshot(view, shown, png, resolution=RESOLUTION):
    """Shows `shown` alone in the view and saves it."""
    for proxy in simple.GetSources().values():
        simple.Hide(proxy, view)
    shown(view)
    simple.ResetCamera(view)
    simple.Render(view)
    simple.SaveScreenshot(png, view, ImageResolution=resolution)


def main(plugin, face_file, element_size, out_dir):
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    name = os.path.splitext(os.path.basename(face_file))[0]
    marker, diagram, partition, mesh = four_stages(simple.XMLPolyDataReader(FileName=[face_file]), element_size)
    counts = {n: field_value(marker, n)
              for n in ("ReflexCount", "ReflexCornerCount", "VirtualReflexCount", "CornerCount", "FaceCount")}
    print("%s at ElementSize %g: %s" % (name, element_size, ", ".join("%s %d" % kv for kv in counts.items())))
    view = new_view()
    out = {suffix: os.path.join(out_dir, name + suffix) for suffix in (
        "_marked.vtp", "_marked.png", "_diagram.vtp", "_partition.vtp", "_partition.png", "_mesh.vtp", "_mesh.vtu",
        "_mesh.png")}
    simple.SaveData(out["_marked.vtp"], proxy=marker)
    screenshot(view, lambda v: show_marked(marker, v), out["_marked.png"])
    print("wrote %s and %s" % (out["_marked.vtp"], out["_marked.png"]))

    print("%s: %d split lines, %d bridges, %d virtual faces (eqn 2 bounds %g .. %g)" % (
        name, field_value(diagram, "SplitLineCount"), field_value(diagram, "BridgeCount"),
        field_value(partition, "VirtualFaceCount"), field_value(partition, "LowerBound"),
        field_value(partition, "UpperBound")))
    simple.SaveData(out["_diagram.vtp"], proxy=diagram)
    simple.SaveData(out["_partition.vtp"], proxy=partition)
    screenshot(view, lambda v: show_default(partition, v), out["_partition.png"])
    print("wrote %s, %s, %s" % (out["_diagram.vtp"], out["_partition.vtp"], out["_partition.png"]))

    summary = {n: field_value(mesh, n) for n in SUMMARY}
    print("%s mesh: %d quads, min scaled Jacobian %.3f, %.1f %% of quads within 5 degrees of orthogonal, "
          "%d irregular interior nodes (%.1f %%), %d maps and %d primitives, %d cells smoothed" % (
              name, summary["QuadCount"], summary["MinScaledJacobian"], summary["OrthogonalQuadPercent"],
              summary["IrregularNodeCount"], summary["IrregularNodePercent"], summary["MapFaceCount"],
              summary["PrimitiveFaceCount"], summary["SmoothedCellCount"]))
    simple.SaveData(out["_mesh.vtp"], proxy=mesh)
    simple.SaveData(out["_mesh.vtu"], proxy=simple.MergeBlocks(Input=mesh))  # an unstructured grid, for solvers
    screenshot(view, lambda v: show_default(mesh, v), out["_mesh.png"])
    print("wrote %s, %s, %s" % (out["_mesh.vtp"], out["_mesh.vtu"], out["_mesh.png"]))
    simple.Delete(view)  # before exit: a late teardown of the GL context fails under Xvfb


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4])
