# SPDX-License-Identifier: GPL-3.0-or-later
"""The filters on every rank of a parallel run, as `mpiexec -n 2 pvbatch --symmetric` runs
this script: the reader gives each bundled face to one rank and an empty piece to the other,
where every stage and Submap Mesh must give an empty output without an error (ctest fails on
"ERROR:"); the ranks' outputs together hold what one process makes of the whole face. Then a
.pvtp of two pieces, a face each: each rank meshes its own, and together they hold what one
process makes of both.

Environment: AGS_PLUGIN (the plugin .so), AGS_DATA (Data/), AGS_TEMP (a writable folder)."""
import os
import sys

from paraview.simple import LoadPlugin, XMLPartitionedPolydataReader, XMLPolyDataReader
from vtkmodules.vtkCommonCore import vtkIdTypeArray
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPPolyDataReader
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

from agstest import write_pieces
from artgallerysubmap import vtkSubmapMesh

LoadPlugin(os.environ["AGS_PLUGIN"], remote=False, ns=globals())

# Two faces with holes and one with a fillet, at faces.json's element sizes.
FACES = (("plate_two_slots", 5.0), ("plate_circle_hole", 5.0), ("bracket_fillet", 4.0))
controller = vtkMultiProcessController.GetGlobalController()
rank = controller.GetLocalProcessId()
failures = []


def summed_over_ranks(values):
    """Each value summed over the ranks (every rank gets the sums)."""
    local, total = vtkIdTypeArray(), vtkIdTypeArray()
    for value in values:
        local.InsertNextValue(value)
    total.SetNumberOfValues(len(values))
    controller.AllReduce(local, total, vtkCommunicator.SUM_OP)
    return [total.GetValue(i) for i in range(len(values))]


def counts(polydata):
    return [polydata.GetNumberOfPoints(), polydata.GetNumberOfCells()]


if controller.GetNumberOfProcesses() < 2:
    failures.append("run on 2 or more ranks, got %d" % controller.GetNumberOfProcesses())


def write_two_piece_file():
    """Two bundled faces side by side as the two pieces of a .pvtp (rank 0 writes it)."""
    folder = os.path.join(os.environ["AGS_TEMP"], "mpi_pieces")
    if rank == 0:
        write_pieces(folder, ("plate_two_slots", "l_shape"))
    controller.Barrier()
    return os.path.join(folder, "pieces.pvtp")


CASES = [(os.path.join(os.environ["AGS_DATA"], name + ".vtp"), size, 1) for name, size in FACES]
CASES.append((write_two_piece_file(), 5.0, 2))
for path, size, pieces in CASES:
    name = os.path.basename(path)
    reader = (XMLPolyDataReader if pieces == 1 else XMLPartitionedPolydataReader)(FileName=[path])
    # Defined by LoadPlugin:
    marker = ConcavityMarker(Input=reader, ElementSize=size)  # noqa: F821
    diagram = NotchDiagramBuilder(Input=marker)  # noqa: F821
    partition = VirtualFacePartitioner(Input=diagram)  # noqa: F821
    mesher = SubmapTFIMesher(Input=partition)  # noqa: F821
    one_step = SubmapMesh(Input=reader, ElementSize=size)  # noqa: F821
    local = []
    for proxy in (reader, mesher, one_step):
        proxy.UpdatePipeline()
    local += counts(reader.GetClientSideObject().GetOutputDataObject(0))
    local += counts(mesher.GetClientSideObject().GetOutputDataObject(0))
    for port in (0, 1):
        local += counts(one_step.GetClientSideObject().GetOutputDataObject(port))
    ranks_with_input = summed_over_ranks([1 if local[0] > 0 else 0])[0]
    total = summed_over_ranks(local)
    if rank == 0:
        # One process on the whole input: the serial reference.
        whole = vtkXMLPolyDataReader() if pieces == 1 else vtkXMLPPolyDataReader()
        whole.SetFileName(path)
        serial = vtkSubmapMesh()
        serial.SetInputConnection(whole.GetOutputPort())
        serial.SetElementSize(size)
        serial.Update()
        mesh, virtual_faces = counts(serial.GetOutput(0)), counts(serial.GetOutput(1))
        expected = counts(whole.GetOutput()) + mesh + mesh + virtual_faces
        if ranks_with_input != pieces:
            failures.append("%s: the reader gave input to %d ranks, not %d" % (name, ranks_with_input, pieces))
        if total != expected:
            failures.append("%s: points and cells summed over the ranks %s, serial %s" % (name, total, expected))
        print(("ok   " if total == expected else "FAIL ") + "%s: ranks together %s, serial %s" % (name, total, expected))

if failures:
    print("\n".join("FAIL " + failure for failure in failures))
    sys.exit(1)
