# SPDX-License-Identifier: GPL-3.0-or-later
"""Quality and speed against Gmsh: every bundled face (Data/faces.json) at its element size,
meshed by Gmsh (Frontal-Delaunay for quads, Mesh.Algorithm 8, recombined by the blossom
algorithm, Mesh.RecombinationAlgorithm 1, and separately by blossom full-quad, 3; each with
every input segment a Gmsh line, and again with each run between corners one spline) and
by our pipeline (stages 1 to 4), all judged by
Testing/Python/meshcheck.py. Prints a Markdown table, the totals, and whether Gmsh still
dies with its default Mesh.CrossFieldClosestPoint.

Times are wall times, the median of --repeat runs: for Gmsh, of generate(2) alone (the
geometry built once, the mesh cleared between runs); for ours, alike, of the four stages'
update alone (the filters built once and connected, the first one marked modified between
runs so that all four run again), and separately of a fresh pipeline each run (the filters
built, connected, updated, and the last run's destroyed: what a one-off script pays). Gmsh runs in this process through `import gmsh`
(pvpython runs Debian's python3, where python3-gmsh is), unless --gmsh-subprocess asks for
a /usr/bin/python3 child per mesh; the check of the default option always uses children,
since that run is expected to crash.

Usage: PYTHONPATH=<build>/python pvpython bench/compare_gmsh.py [--faces a,b] [--repeat N]
       [--data DIR] [--gmsh-subprocess] [--no-crash-check]"""
import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import time

from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Testing", "Python"))
sys.path.insert(0, HERE)
# agstest names the bundled faces' folder at import; its ErrorLog is all that is used here.
os.environ.setdefault("AGS_DATA", os.path.join(HERE, "..", "Data"))
import gmsh_face  # noqa: E402
import meshcheck  # noqa: E402
from agstest import ErrorLog  # noqa: E402

from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapTFIMesher,  # noqa: E402
                              vtkVirtualFacePartitioner)

#: The Python with python3-gmsh, for the child processes (pvpython's sys.executable is vtkpython).
SYSTEM_PYTHON = "/usr/bin/python3"
#: (Mesh.RecombinationAlgorithm, spline_corner_turn of gmsh_face.mesh_face, label): every
#: input segment a Gmsh line (Gmsh must put a node on every input point, which on faceted
#: arcs is finer than the element size), or each run between corners turning by more than
#: 30° one spline (Gmsh places its nodes freely along it, as ours go along the input).
GMSH_METHODS = [(1, None, "gmsh blossom (1)"), (3, None, "gmsh blossom full-quad (3)"),
                (1, 30.0, "gmsh blossom (1), splines"), (3, 30.0, "gmsh blossom full-quad (3), splines")]
OURS = "ours (submap TFI)"


def read_face(path):
    """The face's polydata as read, and its loops as lists of (x, y, z) without the closing
    repeat. Loops are closed polylines (the last id or point repeating the first) or
    polygons; anything else is refused."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    face = reader.GetOutput()
    loops, ids = [], vtkIdList()
    for cells, polygon in ((face.GetLines(), False), (face.GetPolys(), True)):
        cells.InitTraversal()
        while cells.GetNextCell(ids):
            loop = [face.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
            if not polygon:
                if loop[0] != loop[-1]:
                    raise ValueError("%s: an open polyline; this bench takes closed loops only" % path)
                loop = loop[:-1]
            loops.append([list(p) for p in loop])
    if not loops:
        raise ValueError("%s: no loop" % path)
    return face, loops


def face_area(loops):
    """The outer (largest) loop's area less its holes'."""
    areas = sorted((gmsh_face._loop_area(loop) for loop in loops), reverse=True)
    return areas[0] - sum(areas[1:])


def polydata_of(nodes, polygons):
    """A vtkPolyData of the node coordinates and the polygons (node indices)."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for node in nodes:
        points.InsertNextPoint(node)
    cells = vtkCellArray()
    for polygon in polygons:
        cells.InsertNextCell(len(polygon), polygon)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    return mesh


def gmsh_in_child(request):
    """gmsh_face.mesh_face in a /usr/bin/python3 child: its result, or None and the signal
    or exit code that ended the child."""
    child = subprocess.run([SYSTEM_PYTHON, os.path.join(HERE, "gmsh_face.py")], input=json.dumps(request),
                           capture_output=True, text=True)
    if child.returncode != 0:
        return None, child.returncode
    return json.loads(child.stdout), 0


def how_it_ended(returncode):
    if returncode < 0:
        return signal.Signals(-returncode).name
    return "exit %d" % returncode


def run_gmsh(loops, element_size, algorithm, spline_corner_turn, repeat, in_subprocess):
    """Gmsh's mesh of the face as a vtkPolyData, with the result of gmsh_face.mesh_face."""
    request = {"loops": loops, "element_size": element_size, "recombination_algorithm": algorithm,
               "cross_field_closest_point": 0, "repeat": repeat, "spline_corner_turn": spline_corner_turn}
    if in_subprocess:
        result, returncode = gmsh_in_child(request)
        if result is None:
            raise RuntimeError("the Gmsh child ended by " + how_it_ended(returncode))
    else:
        result = gmsh_face.mesh_face(**request)
    return polydata_of(result["nodes"], result["quads"] + result["triangles"]), result


def our_pipeline(face, element_size):
    """Stages 1 to 4 on the face: the first filter, the mesher, and the log of all their errors."""
    marker = vtkConcavityMarker()
    marker.SetInputData(face)
    marker.SetElementSize(element_size)
    diagram = vtkNotchDiagramBuilder()
    diagram.SetInputConnection(marker.GetOutputPort())
    partition = vtkVirtualFacePartitioner()
    partition.SetInputConnection(diagram.GetOutputPort())
    mesher = vtkSubmapTFIMesher()
    mesher.SetInputConnection(partition.GetOutputPort())
    return marker, mesher, ErrorLog(marker, diagram, partition, mesher)


def run_ours(face, element_size, repeat):
    """Our output, the median wall times of updating a built pipeline (all four stages rerun)
    and of building and updating a fresh one, and the errors."""
    fresh = []
    for _ in range(repeat):
        start = time.perf_counter()
        first, last, errors = our_pipeline(face, element_size)
        last.Update()
        fresh.append(time.perf_counter() - start)
    rerun = []
    for _ in range(repeat):
        start = time.perf_counter()
        first.Modified()
        last.Update()
        rerun.append(time.perf_counter() - start)
    return last.GetOutput(), statistics.median(rerun), statistics.median(fresh), errors.messages


def percent(value):
    return "-" if value is None else "%.1f" % value


def table_row(face, method, milliseconds, summary):
    return "| %s | %s | %.2f | %d | %d | %s | %s | %s | %s |" % (
        face, method, milliseconds, summary["quads"], summary["triangles"],
        percent(summary["percent_quads_within_5_degrees"]),
        "-" if summary["min_scaled_jacobian"] is None else "%.3f" % summary["min_scaled_jacobian"],
        percent(summary["percent_irregular_interior_nodes"]), "yes" if summary["conforming"] else "no")


def mesh_notes(name, method, summary, area_of_face, element_size):
    """What a mesh gets wrong beyond the table's columns: a boundary node off the input
    boundary, an area that is not the face's, cells with a negative Jacobian, boundary
    edges that chain into no loop, cells turned over."""
    notes = []
    tolerance = 1e-6 * element_size
    if summary.get("max_boundary_distance") is not None and summary["max_boundary_distance"] > tolerance:
        notes.append("a boundary node %.3g off the input boundary" % summary["max_boundary_distance"])
    if abs(summary["area"] - area_of_face) > 1e-6 * area_of_face:
        notes.append("area %.9g, the face's %.9g" % (summary["area"], area_of_face))
    if summary["open_boundary_chains"]:
        notes.append("%d boundary chains that close no loop" % summary["open_boundary_chains"])
    if summary["cells_with_negative_jacobian"]:
        notes.append("%d cells with a negative scaled Jacobian against the face normal (Verdict's minimum: %.3f)"
                     % (summary["cells_with_negative_jacobian"], summary["min_scaled_jacobian_vtk"]))
    if summary["misoriented_edges"]:
        notes.append("%d interior edges walked the same way by both cells" % summary["misoriented_edges"])
    if summary["other_cells"]:
        notes.append("%d cells neither quad nor triangle" % summary["other_cells"])
    return ["%s, %s: %s" % (name, method, note) for note in notes]


def check_default_closest_point(loops, element_size, algorithm):
    """How a Gmsh child with the default Mesh.CrossFieldClosestPoint ends: "ok" or the signal."""
    request = {"loops": loops, "element_size": element_size, "recombination_algorithm": algorithm,
               "cross_field_closest_point": None, "repeat": 1}
    result, returncode = gmsh_in_child(request)
    return "ok" if result is not None else how_it_ended(returncode)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--faces", help="comma-separated face names (default: all of faces.json)")
    parser.add_argument("--repeat", type=int, default=3, help="runs per mesh; the median time is shown")
    parser.add_argument("--data", default=os.path.join(HERE, "..", "Data"), help="the Data folder")
    parser.add_argument("--gmsh-subprocess", action="store_true",
                        help="run Gmsh in a /usr/bin/python3 child per mesh instead of in this process")
    parser.add_argument("--no-crash-check", action="store_true",
                        help="skip the runs with Gmsh's default Mesh.CrossFieldClosestPoint")
    args = parser.parse_args()
    faces = json.load(open(os.path.join(args.data, "faces.json")))
    if args.faces:
        wanted = args.faces.split(",")
        unknown = sorted(set(wanted) - {f["name"] for f in faces})
        if unknown:
            parser.error("no such face in faces.json: " + ", ".join(unknown))
        faces = [f for f in faces if f["name"] in wanted]

    methods = [label for _, _, label in GMSH_METHODS] + [OURS]
    totals = {label: 0.0 for label in methods}
    fresh_total, fresh_rows = 0.0, []
    ours_complete = True
    rows, notes, failures, crash_checks, version = [], [], [], [], None
    for entry in faces:
        name, size = entry["name"], float(entry["element_size"])
        face, loops = read_face(os.path.join(args.data, entry["file"]))
        area_of_face = face_area(loops)
        for algorithm, splines, label in GMSH_METHODS:
            try:
                mesh, result = run_gmsh(loops, size, algorithm, splines, args.repeat, args.gmsh_subprocess)
            except Exception as error:
                failures.append("%s, %s: %s" % (name, label, error))
                rows.append("| %s | %s | - | failed: %s |  |  |  |  |  |" % (name, label, error))
                continue
            version = result["gmsh_version"]
            if result["errors"]:
                failures.append("%s, %s: %s" % (name, label, "; ".join(result["errors"])))
            if len({tuple(c) for c in result["counts_per_run"]}) > 1:
                notes.append("%s, %s: runs gave different meshes %s" % (name, label, result["counts_per_run"]))
            if not result["quads"] and not result["triangles"]:
                failures.append("%s, %s: no elements" % (name, label))
                rows.append("| %s | %s | %.2f | 0 | 0 | - | - | - | - |" % (name, label, 1e3 * result["median_seconds"]))
                continue
            summary = meshcheck.summary(mesh, face=face)
            totals[label] += result["median_seconds"]
            rows.append(table_row(name, label, 1e3 * result["median_seconds"], summary))
            notes += mesh_notes(name, label, summary, area_of_face, size)
        output, seconds, fresh_seconds, errors = run_ours(face, size, args.repeat)
        if errors:
            ours_complete = False
            failures.append("%s, %s: %s" % (name, OURS, "; ".join(errors)))
            rows.append("| %s | %s | - | error: %s |  |  |  |  |  |" % (name, OURS, errors[0]))
        else:
            summary = meshcheck.summary(output, face=face)
            totals[OURS] += seconds
            fresh_total += fresh_seconds
            fresh_rows.append("| %s | %.2f | %.2f |" % (name, 1e3 * seconds, 1e3 * fresh_seconds))
            rows.append(table_row(name, OURS, 1e3 * seconds, summary))
            notes += mesh_notes(name, OURS, summary, area_of_face, size)
        if not args.no_crash_check:
            for algorithm, splines, label in GMSH_METHODS:
                if splines is None:
                    crash_checks.append((name, label, check_default_closest_point(loops, size, algorithm)))

    print("Gmsh %s, Mesh.Algorithm 8, Mesh.RecombineAll 1, Mesh.CrossFieldClosestPoint 0, "
          "Mesh.MeshSizeMin = Mesh.MeshSizeMax = the face's element size; Gmsh %s; "
          "median of %d runs." % (version or "?", "in a child process" if args.gmsh_subprocess else "in process",
                                  args.repeat))
    print()
    print("| face | method | time ms | quads | triangles | % quads within 5° | min SJ | % irregular interior nodes | conforming |")
    print("|---|---|---:|---:|---:|---:|---:|---:|---|")
    for row in rows:
        print(row)
    print()
    line = ", ".join("%s %.1f ms" % (label, 1e3 * totals[label]) for _, _, label in GMSH_METHODS)
    if ours_complete:
        ratios = ", ".join("%s / ours %.2f" % (label, totals[label] / totals[OURS]) for _, _, label in GMSH_METHODS)
        print("Totals: %s, %s %.1f ms; %s." % (line, OURS, 1e3 * totals[OURS], ratios))
        print()
        print("Ours with a fresh pipeline each run (built, updated, the last run's destroyed):")
        print()
        print("| face | update ms | fresh pipeline ms |")
        print("|---|---:|---:|")
        for row in fresh_rows:
            print(row)
        ratios = ", ".join("%s / ours %.2f" % (label, totals[label] / fresh_total) for _, _, label in GMSH_METHODS)
        print()
        print("Totals with a fresh pipeline each run: ours %.1f ms; %s." % (1e3 * fresh_total, ratios))
    else:
        print("Totals: %s; %s: errors, no ratio." % (line, OURS))
    if failures:
        print()
        print("Failures:")
        for failure in failures:
            print("- " + failure)
    if notes:
        print()
        print("Notes:")
        for note in notes:
            print("- " + note)
    if crash_checks:
        crashed = [c for c in crash_checks if c[2] != "ok"]
        print()
        print("With Gmsh's default Mesh.CrossFieldClosestPoint (1), Mesh.Algorithm 8 ended by %s on %d of %d "
              "runs (a /usr/bin/python3 child each, without VTK)." % (
                  ", ".join(sorted({c[2] for c in crashed})) or "nothing", len(crashed), len(crash_checks)))
        survived = [c for c in crash_checks if c[2] == "ok"]
        if crashed and survived:
            print("It meshed: " + ", ".join("%s (%s)" % (n, label) for n, label, _ in survived))


if __name__ == "__main__":
    main()
