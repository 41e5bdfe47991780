# SPDX-License-Identifier: GPL-3.0-or-later
"""The pvserver recipe of docs/USER_GUIDE.md, as a user follows it: `mpiexec -n 2 pvserver`
started, a client (pvpython here, the GUI alike) connects to it, loads the plugin on the
server, and applies Submap Mesh to a .pvtp of two pieces, a face each, so that each rank
meshes one. The mesh fetched to the client holds what one process makes of both faces.

Environment: AGS_PLUGIN (the plugin .so), AGS_DATA (Data/), AGS_TEMP (a writable folder),
AGS_MPIEXEC and AGS_PVSERVER (the programs)."""
import os
import socket
import subprocess
import sys
import threading

from paraview import servermanager
from paraview.simple import Connect, Disconnect, LoadPlugin, XMLPartitionedPolydataReader
from vtkmodules.vtkIOXML import vtkXMLPPolyDataReader

from agstest import write_pieces
from artgallerysubmap import vtkSubmapMesh

ELEMENT_SIZE = 5.0
FACES = ("plate_two_slots", "l_shape")
SERVER_START_SECONDS = 60


def two_piece_file():
    """The two faces side by side as the two pieces of a .pvtp; also their union, for the
    serial reference."""
    path = write_pieces(os.path.join(os.environ["AGS_TEMP"], "pvserver_recipe"), FACES)
    whole = vtkXMLPPolyDataReader()
    whole.SetFileName(path)
    whole.Update()
    return path, whole.GetOutput()


def free_port():
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        return probe.getsockname()[1]


def start_server(port):
    """`mpiexec -n 2 pvserver`, once it accepts connections (it takes seconds to start);
    its output echoed here."""
    # pvpython is a singleton MPI process: a child mpiexec that inherits its Open MPI and
    # PMIx variables takes itself for part of that job and exits.
    environment = {key: value for key, value in os.environ.items()
                   if key.startswith("OMPI_ALLOW") or not key.startswith(("OMPI_", "PMIX_"))}
    server = subprocess.Popen([os.environ["AGS_MPIEXEC"], "-n", "2", "--oversubscribe", os.environ["AGS_PVSERVER"],
                               "--server-port=%d" % port], env=environment, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT, text=True)
    listening = threading.Event()
    server.echo = True

    def echo():
        for line in server.stdout:
            if server.echo:
                print("pvserver: " + line.rstrip(), flush=True)
            if line.startswith("Accepting connection"):
                listening.set()
    threading.Thread(target=echo, daemon=True).start()
    if not listening.wait(SERVER_START_SECONDS):
        server.kill()
        sys.exit("FAIL pvserver did not accept connections within %d s (exit %s)" % (SERVER_START_SECONDS, server.poll()))
    return server


def main():
    path, both = two_piece_file()
    serial = vtkSubmapMesh()
    serial.SetInputData(both)
    serial.SetElementSize(ELEMENT_SIZE)
    serial.Update()
    expected = [serial.GetOutput().GetNumberOfPoints(), serial.GetOutput().GetNumberOfCells()]

    port = free_port()
    server = start_server(port)
    try:
        Connect("localhost", port)
        ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
        LoadPlugin(os.environ["AGS_PLUGIN"], remote=True, ns=globals())
        reader = XMLPartitionedPolydataReader(FileName=[path])
        mesh = SubmapMesh(Input=reader, ElementSize=ELEMENT_SIZE)  # noqa: F821 (LoadPlugin defines it)
        mesh.UpdatePipeline()
        fetched = servermanager.Fetch(mesh)
        got = [fetched.GetNumberOfPoints(), fetched.GetNumberOfCells()]
        Disconnect()
    finally:
        # pvserver waits on for its next client (the GUI's Disconnect ends it; pvpython's
        # does not): stopped, its stack trace on SIGTERM no longer echoed.
        server.echo = False
        server.terminate()
        server.wait(timeout=30)
    failures = []
    if ranks != 2:
        failures.append("the server has %d ranks, not 2" % ranks)
    if got != expected:
        failures.append("the server's mesh has %s points and cells, one process's %s" % (got, expected))
    print("pvserver on %d ranks: mesh %s points and cells, serial %s" % (ranks, got, expected))
    if failures:
        print("\n".join("FAIL " + failure for failure in failures))
        sys.exit(1)


if __name__ == "__main__":
    main()
