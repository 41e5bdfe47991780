# SPDX-License-Identifier: GPL-3.0-or-later
"""Runs the four stages on a face through the plugin (Concavity Marker, Notch Diagram Builder,
Virtual Face Partitioner, Submap TFI Mesher), writes <name>_marked.vtp/.png,
<name>_diagram.vtp, <name>_partition.vtp/.png and the quad mesh <name>_mesh.vtu/.vtp/.png,
and prints the mesh's quality summary.
Usage: pvpython run_face.py PLUGIN.so FACE.vtp ELEMENT_SIZE OUTPUT_DIR"""
import os
import sys

from paraview.simple import (ColorBy, Delete, MergeBlocks, GetActiveViewOrCreate, GetColorTransferFunction, Hide, LoadPlugin,
                             Render, ResetCamera, SaveData, SaveScreenshot, Show, XMLPolyDataReader)

plugin, face_file, element_size, out_dir = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
LoadPlugin(plugin, remote=False, ns=globals())
name = os.path.splitext(os.path.basename(face_file))[0]

face = XMLPolyDataReader(FileName=[face_file])
marker = ConcavityMarker(Input=face, ElementSize=element_size)  # noqa: F821 (from LoadPlugin)
marker.UpdatePipeline()
counts = {n: marker.FieldData[n].GetRange()[0]
          for n in ("ReflexCount", "ReflexCornerCount", "VirtualReflexCount", "CornerCount", "FaceCount")}
print("%s at ElementSize %g: %s" % (name, element_size, ", ".join("%s %d" % kv for kv in counts.items())))

vtp = os.path.join(out_dir, name + "_marked.vtp")
SaveData(vtp, proxy=marker)

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [900, 600]
view.OrientationAxesVisibility = 0
display = Show(marker, view)
ColorBy(display, ("POINTS", "VertexKind"))
lut = GetColorTransferFunction("VertexKind")
lut.InterpretValuesAsCategories = 1
lut.Annotations = ["0", "boundary node", "1", "corner", "2", "reflex", "3", "virtual reflex"]
lut.IndexedColors = [0.6, 0.6, 0.6, 0.2, 0.4, 0.9, 0.9, 0.1, 0.1, 1.0, 0.6, 0.0]
display.SetScalarBarVisibility(view, True)
display.PointSize = 10
display.RenderPointsAsSpheres = 1
display.LineWidth = 2
view.CameraParallelProjection = 1
ResetCamera(view)
Render(view)
png = os.path.join(out_dir, name + "_marked.png")
SaveScreenshot(png, view, ImageResolution=[900, 600])
print("wrote %s and %s" % (vtp, png))

# Stages 2 and 3 with their defaults; the partition as ParaView shows it by default.
diagram = NotchDiagramBuilder(Input=marker)  # noqa: F821 (from LoadPlugin)
partition = VirtualFacePartitioner(Input=diagram)  # noqa: F821 (from LoadPlugin)
partition.UpdatePipeline()
print("%s: %d split lines, %d bridges, %d virtual faces (eqn 2 bounds %g .. %g)" % (
    name, diagram.FieldData["SplitLineCount"].GetRange()[0], diagram.FieldData["BridgeCount"].GetRange()[0],
    partition.FieldData["VirtualFaceCount"].GetRange()[0], partition.FieldData["LowerBound"].GetRange()[0],
    partition.FieldData["UpperBound"].GetRange()[0]))
outputs = [os.path.join(out_dir, name + suffix) for suffix in ("_diagram.vtp", "_partition.vtp", "_partition.png")]
SaveData(outputs[0], proxy=diagram)
SaveData(outputs[1], proxy=partition)
Hide(marker, view)
Show(partition, view)
Render(view)
SaveScreenshot(outputs[2], view, ImageResolution=[900, 600])
print("wrote %s" % ", ".join(outputs))

# Stage 4: the quad mesh, shown as ParaView shows it by default (surface with edges,
# coloured by VirtualFaceColor), and its quality summary from the filter's field data.
mesh = SubmapTFIMesher(Input=partition)  # noqa: F821 (from LoadPlugin)
mesh.UpdatePipeline()
summary = {n: mesh.FieldData[n].GetRange()[0] for n in (
    "QuadCount", "MinScaledJacobian", "OrthogonalQuadPercent", "IrregularNodeCount", "IrregularNodePercent",
    "MapFaceCount", "PrimitiveFaceCount", "SmoothedCellCount")}
print("%s mesh: %d quads, min scaled Jacobian %.3f, %.1f %% of quads within 5 degrees of orthogonal, "
      "%d irregular interior nodes (%.1f %%), %d maps and %d primitives, %d cells smoothed" % (
          name, summary["QuadCount"], summary["MinScaledJacobian"], summary["OrthogonalQuadPercent"],
          summary["IrregularNodeCount"], summary["IrregularNodePercent"], summary["MapFaceCount"],
          summary["PrimitiveFaceCount"], summary["SmoothedCellCount"]))
meshes = [os.path.join(out_dir, name + suffix) for suffix in ("_mesh.vtp", "_mesh.vtu", "_mesh.png")]
SaveData(meshes[0], proxy=mesh)
SaveData(meshes[1], proxy=MergeBlocks(Input=mesh))  # an unstructured grid, for solvers' readers
Hide(partition, view)
Show(mesh, view)
Render(view)
SaveScreenshot(meshes[2], view, ImageResolution=[900, 600])
print("wrote %s" % ", ".join(meshes))
Delete(view)  # before exit: a late teardown of the GL context fails under Xvfb
