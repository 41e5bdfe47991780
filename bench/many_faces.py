# SPDX-License-Identifier: GPL-3.0-or-later
"""A model of many faces meshed in one call of Submap Mesh (vtkSubmapMesh): the bundled
faces in turn, each scaled to element size 5 (faces.json's size for it becomes 5) and
translated to its own place on a grid, all in one vtkPolyData. Prints a Markdown table row
per thread count: median seconds of the whole filter, faces per second, quads, speed-up.

Under `mpiexec -n N --bind-to none pvbatch --symmetric bench/many_faces.py --ranks` (Open
MPI binds each rank to a core otherwise, which another job on the core slows), each rank builds the
faces i with i % N == rank (as a reader of an N-piece .pvtp gives each rank whole faces),
and rank 0 prints the slowest rank's time (between two barriers) against one rank's.

With --stages it runs the four stage filters chained instead and prints, per stage and thread
count, the median wall seconds, the process's CPU seconds (all threads) and the calling
thread's: the calling thread works through the serial steps and its share of the faces, so
on free cores its CPU time is the stage's wall time, and one thread's CPU time over it the
speed-up the cores would give. Those hold on a machine others share, where wall times do not.

Usage: PYTHONPATH=<build>/python pvpython bench/many_faces.py [--faces N] [--repeat R]
       [--threads 1,2] [--ranks] [--stages] [--data Data]"""
import argparse
import json
import os
import statistics
import time

from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapMesh,
                              vtkSubmapTFIMesher, vtkVirtualFacePartitioner)

ELEMENT_SIZE = 5.0

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--faces", type=int, default=10000)
parser.add_argument("--repeat", type=int, default=3)
parser.add_argument("--threads", default="1,2")
parser.add_argument("--ranks", action="store_true", help="run under mpiexec: one piece per rank")
parser.add_argument("--stages", action="store_true", help="time the four stages one by one")
parser.add_argument("--data", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Data"))
args = parser.parse_args()


def moved(polydata, transform):
    """A copy of the polydata moved by the vtkTransform."""
    flt = vtkTransformPolyDataFilter()
    flt.SetInputData(polydata)
    flt.SetTransform(transform)
    flt.Update()
    return flt.GetOutput()


def scaled_faces():
    """Each bundled face scaled to ELEMENT_SIZE, its lower-left corner at the origin."""
    faces = []
    for entry in json.load(open(os.path.join(args.data, "faces.json"))):
        reader = vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(args.data, entry["file"]))
        reader.Update()
        face = reader.GetOutput()
        x0, _, y0, _, _, _ = face.GetBounds()
        scale = ELEMENT_SIZE / entry["element_size"]
        transform = vtkTransform()
        transform.Scale(scale, scale, 1.0)
        transform.Translate(-x0, -y0, 0.0)
        faces.append(moved(face, transform))
    return faces


def model(count, keep=lambda index: True):
    """`count` faces on a square grid of cells as wide as the widest face, plus a margin;
    only those `keep` accepts."""
    shapes = scaled_faces()
    cell = max(max(s.GetBounds()[1], s.GetBounds()[3]) for s in shapes) + 2 * ELEMENT_SIZE
    columns = max(1, int(count ** 0.5))
    append = vtkAppendPolyData()
    for index in range(count):
        if not keep(index):
            continue
        transform = vtkTransform()
        transform.Translate(cell * (index % columns), cell * (index // columns), 0.0)
        append.AddInputData(moved(shapes[index % len(shapes)], transform))
    append.Update()
    return append.GetOutput()


def mesher(polydata, threads):
    submap = vtkSubmapMesh()
    submap.SetInputData(polydata)
    submap.SetElementSize(ELEMENT_SIZE)
    submap.SetNumberOfThreads(threads)
    return submap


def quads(submap):
    return submap.GetOutput().GetNumberOfCells()


def timed(run):
    seconds = []
    for _ in range(args.repeat):
        start = time.perf_counter()
        run()
        seconds.append(time.perf_counter() - start)
    return statistics.median(seconds)


def rerun(submap):
    submap.Modified()
    submap.Update()


def threads_table():
    polydata = model(args.faces)
    print("Submap Mesh on %d faces in one input (%d points), median of %d runs" % (
        args.faces, polydata.GetNumberOfPoints(), args.repeat))
    print()
    print("| threads | seconds | faces/s | quads | speed-up |")
    print("|---:|---:|---:|---:|---:|")
    one = None
    for threads in (int(t) for t in args.threads.split(",")):
        submap = mesher(polydata, threads)
        seconds = timed(lambda: rerun(submap))
        one = one or seconds
        print("| %d | %.2f | %.0f | %d | %.2f |" % (threads, seconds, args.faces / seconds, quads(submap), one / seconds))


def ranks_table():
    from vtkmodules.vtkCommonCore import vtkDoubleArray
    from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController

    controller = vtkMultiProcessController.GetGlobalController()
    rank, size = controller.GetLocalProcessId(), controller.GetNumberOfProcesses()

    def slowest(seconds):
        local, result = vtkDoubleArray(), vtkDoubleArray()
        local.InsertNextValue(seconds)
        result.SetNumberOfValues(1)
        controller.AllReduce(local, result, vtkCommunicator.MAX_OP)
        return result.GetValue(0)

    def run_on_ranks(submap):
        controller.Barrier()
        start = time.perf_counter()
        rerun(submap)
        return slowest(time.perf_counter() - start)

    mine = mesher(model(args.faces, lambda index: index % size == rank), 1)
    parallel = statistics.median(run_on_ranks(mine) for _ in range(args.repeat))
    # One rank alone with the whole model, the others idle: the serial time to compare.
    whole = mesher(model(args.faces) if rank == 0 else model(0), 1)
    serial = statistics.median(run_on_ranks(whole) for _ in range(args.repeat))
    if rank == 0:
        print("Submap Mesh on %d faces, one thread a rank, median of %d runs (the slowest rank)" % (
            args.faces, args.repeat))
        print()
        print("| ranks | seconds | faces/s | speed-up |")
        print("|---:|---:|---:|---:|")
        print("| 1 | %.2f | %.0f | 1.00 |" % (serial, args.faces / serial))
        print("| %d | %.2f | %.0f | %.2f |" % (size, parallel, args.faces / parallel, serial / parallel))


def stages_table():
    polydata = model(args.faces)
    print("The four stages chained on %d faces (%d points), median of %d runs; CPU seconds of "
          "the whole process (every thread)" % (args.faces, polydata.GetNumberOfPoints(), args.repeat))
    print()
    print("| threads | stage | wall s | CPU s | calling thread's CPU s | speed-up on free cores |")
    print("|---:|---|---:|---:|---:|---:|")
    one_thread = {}
    for threads in (int(t) for t in args.threads.split(",")):
        marker = vtkConcavityMarker()
        marker.SetInputData(polydata)
        marker.SetElementSize(ELEMENT_SIZE)
        diagram = vtkNotchDiagramBuilder()
        partitioner = vtkVirtualFacePartitioner()
        mesher = vtkSubmapTFIMesher()
        mesher.VerifyPartitionOff()  # as in Submap Mesh: the partitioner has checked it
        stages = [("1 marker", marker), ("2 diagram", diagram), ("3 partition", partitioner),
                  ("4 mesher", mesher)]
        for (_, before), (_, after) in zip(stages, stages[1:]):
            after.SetInputConnection(before.GetOutputPort())
        for _, stage in stages:
            if hasattr(stage, "SetNumberOfThreads"):
                stage.SetNumberOfThreads(threads)
        mesher.Update()  # each stage then reruns on its cached input
        for name, stage in stages:
            walls, cpus, callings = [], [], []
            for _ in range(args.repeat):
                stage.Modified()
                wall, cpu, calling = time.perf_counter(), time.process_time(), time.thread_time()
                stage.Update()
                walls.append(time.perf_counter() - wall)
                cpus.append(time.process_time() - cpu)
                callings.append(time.thread_time() - calling)
            wall, cpu, calling = (statistics.median(v) for v in (walls, cpus, callings))
            one_thread.setdefault(name, cpu)
            print("| %d | %s | %.2f | %.2f | %.2f | %.2f |" % (threads, name, wall, cpu, calling,
                                                         one_thread[name] / calling))


if args.ranks:
    ranks_table()
elif args.stages:
    stages_table()
else:
    threads_table()
