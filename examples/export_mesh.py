# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes a face with the plugin and writes the quad mesh for solvers: VTK .vtu and .vtp
(ParaView's writers), Exodus II .exo (ParaView's vtkExodusIIWriter, one element block per
input face, from FaceId), Gmsh .msh 4.1 and Abaqus .inp (meshio, Debian python3-meshio;
the .inp with an element set per face).

Usage: pvpython examples/export_mesh.py [FACE.vtp] [ELEMENT_SIZE] [OUTPUT_DIR] [--plugin PLUGIN.so]
(defaults: Data/bracket_fillet.vtp, 4, build/output/export, the plugin of build/)."""
import argparse
import os
import sys

import meshio
import numpy
from vtkmodules.numpy_interface import dataset_adapter
from vtkmodules.vtkCommonCore import vtkIntArray
from vtkmodules.vtkFiltersCore import vtkAppendFilter
from vtkmodules.vtkIOExodus import vtkExodusIIWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridWriter

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
DEFAULT_PLUGIN = os.path.join(ROOT, "build", "lib", "paraview-5.11", "plugins", "ArtGallerySubmap", "ArtGallerySubmap.so")


def mesh_face(face_file, element_size, plugin):
    """The quad mesh of the face (a vtkPolyData), by the four stages in paraview.simple."""
    from paraview import servermanager, simple
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    marker = simple.ConcavityMarker(Input=simple.XMLPolyDataReader(FileName=[face_file]), ElementSize=element_size)
    mesher = simple.SubmapTFIMesher(Input=simple.VirtualFacePartitioner(Input=simple.NotchDiagramBuilder(Input=marker)))
    mesher.UpdatePipeline()
    return servermanager.Fetch(mesher)


def unstructured(mesh):
    """The mesh as a vtkUnstructuredGrid with an int cell array ElementBlockId = FaceId + 1
    (Exodus block ids are positive integers)."""
    append = vtkAppendFilter()
    append.AddInputData(mesh)
    append.Update()
    grid = append.GetOutput()
    face_ids = grid.GetCellData().GetArray("FaceId")
    blocks = vtkIntArray()
    blocks.SetName("ElementBlockId")
    blocks.SetNumberOfTuples(grid.GetNumberOfCells())
    for c in range(grid.GetNumberOfCells()):
        blocks.SetValue(c, int(face_ids.GetTuple1(c)) + 1)
    grid.GetCellData().AddArray(blocks)
    return grid


def to_meshio(mesh):
    """The quads as a meshio.Mesh, with an element set per input face (FaceId), which the
    Abaqus writer keeps as ELSETs face_0, face_1, ...; Gmsh's MSH 4.1 writer of meshio 7.0
    writes no $Entities section, so there every quad is in entity 0 and the faces are not
    told apart (the .exo blocks and the .vtu's FaceId keep them)."""
    wrapped = dataset_adapter.WrapDataObject(mesh)
    quads = numpy.asarray(wrapped.Polygons).reshape(-1, 5)
    if (quads[:, 0] != 4).any():
        raise ValueError("the mesh holds cells other than quads")
    face_ids = numpy.asarray(wrapped.CellData["FaceId"], dtype=int)
    cell_sets = {"face_%d" % f: [numpy.flatnonzero(face_ids == f)] for f in numpy.unique(face_ids)}
    return meshio.Mesh(numpy.asarray(wrapped.Points, dtype=float), [("quad", quads[:, 1:].astype(int))],
                       cell_sets=cell_sets)


def export(mesh, out_dir, name):
    """Writes the mesh in every format; returns the paths by format."""
    os.makedirs(out_dir, exist_ok=True)
    paths = {fmt: os.path.join(out_dir, name + "." + fmt) for fmt in ("vtu", "vtp", "exo", "msh", "inp")}
    grid = unstructured(mesh)
    for writer, data, fmt in ((vtkXMLUnstructuredGridWriter(), grid, "vtu"), (vtkXMLPolyDataWriter(), mesh, "vtp")):
        writer.SetInputData(data)
        writer.SetFileName(paths[fmt])
        if not writer.Write():
            raise RuntimeError("could not write " + paths[fmt])
    exodus = vtkExodusIIWriter()
    exodus.SetInputData(grid)
    exodus.SetFileName(paths["exo"])
    exodus.SetBlockIdArrayName("ElementBlockId")
    exodus.WriteOutBlockIdArrayOn()
    exodus.Write()
    if not os.path.exists(paths["exo"]):
        raise RuntimeError("vtkExodusIIWriter wrote no " + paths["exo"])
    quads = to_meshio(mesh)
    meshio.write(paths["msh"], meshio.Mesh(quads.points, quads.cells), file_format="gmsh", binary=False)  # MSH 4.1
    meshio.write(paths["inp"], quads, file_format="abaqus")
    return paths


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("face", nargs="?", default=os.path.join(ROOT, "Data", "bracket_fillet.vtp"))
    parser.add_argument("element_size", nargs="?", type=float, default=4.0)
    parser.add_argument("out_dir", nargs="?", default=os.path.join(ROOT, "build", "output", "export"))
    parser.add_argument("--plugin", default=os.environ.get("AGS_PLUGIN", DEFAULT_PLUGIN))
    args = parser.parse_args()
    mesh = mesh_face(args.face, args.element_size, args.plugin)
    name = os.path.splitext(os.path.basename(args.face))[0]
    paths = export(mesh, args.out_dir, name)
    print("%d nodes, %d quads written to %s" % (mesh.GetNumberOfPoints(), mesh.GetNumberOfCells(),
                                               ", ".join(paths[f] for f in sorted(paths))))
    return 0


if __name__ == "__main__":
    sys.exit(main())
