# SPDX-License-Identifier: GPL-3.0-or-later
"""Property test: random valid faces (face_families: rectilinear, near-rectilinear, star-
shaped, filleted with round holes; half of each with holes), many to one input, through the
four stages (the real filters, at ElementSize 0.5, each face scaled by 0.75-1.5). Every
face is valid by construction, so any error is a failure. Checked on every face:

- the partition (stage 3): the partitioner's own exact check, every pair tested
  (VerifyEveryPair: simple virtual faces, no overlap, exact tiling), and independently:
  every virtual face counter-clockwise, no edge walked twice the same way, their areas
  summing to the area of stage 1's loops;
- the mesh (stage 4): quads only, finite; conforming: no edge in more than two quads, none
  walked the same way by two, and the edges of one quad walking each input loop exactly
  once, every end on the input boundary (so no hanging node, no duplicate point, no gap);
  no inverted quad (the scaled Jacobian, vtkMeshQuality's and around the face normal, > 0);
  every input corner (a point turning by more than stage 1's FeatureAngle) a mesh node;
  the walk enclosing the face's area, and the quads' areas summing to it (exactly when every
  input point is a node; else within what the chords cut off arcs: the perimeter times the
  input points' largest distance from the mesh's boundary).

Distances within 1e-9 of the face's size, areas within 1e-9 of its area.

Usage: pvpython test_property_faces.py [--faces N] [--seed S] [--batch B] [--workers W]
       pvpython test_property_faces.py --face LABEL   (one face, its loops printed)
(the build's python folder and this folder on PYTHONPATH). A failing face is named by its
label, family:holes:seed:index, which --face reruns alone."""
import argparse
import multiprocessing
import os
import random
import sys
import time
from collections import Counter

import numpy
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from agstest import ErrorLog
from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapTFIMesher,
                              vtkVirtualFacePartitioner)
import face_families
import meshcheck

ELEMENT_SIZE = 0.5
RELATIVE_TOLERANCE = 1e-9
#: Degrees: points turning by the feature angle within this may be corners or not.
CORNER_ANGLE_MARGIN = 1e-6
#: Faces of one input lie in rows this many apart, with gaps of this between them.
GAP = 2.0
ROW_WIDTH = 200.0


class Face:
    """One random face: its label (family:holes:seed:index), loops (m x 2 arrays, placed),
    and what the checks compare with: its area, perimeter and size (its box's diagonal)."""

    def __init__(self, label):
        self.label = label
        family, holes, seed, index = label.split(":")
        rng = random.Random(label)
        scale = rng.uniform(0.75, 1.5)
        loops = face_families.FAMILIES[family]("%s:%s" % (seed, index), holes == "1")
        self.loops = [scale * numpy.array(loop, dtype=float) for loop in loops]
        self.offset = numpy.zeros(2)
        edges = [numpy.roll(loop, -1, axis=0) - loop for loop in self.loops]
        areas = [abs(0.5 * float(numpy.sum(loop[:, 0] * edge[:, 1] - loop[:, 1] * edge[:, 0])))
                 for loop, edge in zip(self.loops, edges)]
        self.area = areas[0] - sum(areas[1:])
        self.perimeter = float(sum(numpy.sqrt((edge * edge).sum(axis=1)).sum() for edge in edges))
        self.size = float(numpy.hypot(*self.extent()))
        # The turn at each point, between the edges into and out of it, in degrees.
        turns = []
        for edge in edges:
            heading = numpy.arctan2(edge[:, 1], edge[:, 0])
            turns.append(numpy.degrees(numpy.abs(numpy.mod(heading - numpy.roll(heading, 1) + numpy.pi,
                                                           2.0 * numpy.pi) - numpy.pi)))
        self.turns = numpy.concatenate(turns)

    def place(self, offset):
        """Moves the face's lowest corner of its box to `offset` (where in a batch it lies:
        the coordinates decide ties, so a face fails where it failed)."""
        low = numpy.concatenate(self.loops).min(axis=0)
        self.loops = [loop - low + offset for loop in self.loops]
        self.offset = numpy.array(offset, dtype=float)

    def name(self):
        return "%s@%.17g,%.17g" % (self.label, self.offset[0], self.offset[1])

    def extent(self):
        points = numpy.concatenate(self.loops)
        return points.max(axis=0) - points.min(axis=0)

    def corners(self, feature_angle):
        """The input points that turn by more than the feature angle, k x 2 (by a margin:
        a 12-facet circle turns by 30 degrees, and rounding decides whether stage 1 sees
        more)."""
        return numpy.concatenate(self.loops)[self.turns > feature_angle + CORNER_ANGLE_MARGIN]


def labels(count, seed):
    """count faces, the families and with/without holes in turn."""
    families = sorted(face_families.FAMILIES)
    for index in range(count):
        yield "%s:%d:%d:%d" % (families[index // 2 % len(families)], index % 2, seed, index)


def place_in_rows(faces):
    """Places the faces apart, in rows."""
    x = y = row_height = 0.0
    for face in faces:
        width, height = face.extent()
        if x > 0.0 and x + width > ROW_WIDTH:
            x, y, row_height = 0.0, y + row_height + GAP, 0.0
        face.place((x, y))
        x, row_height = x + width + GAP, max(row_height, height)


def batch_input(faces):
    """The faces (placed) as closed polylines with FaceId = index in `faces`."""
    loops = [loop for face in faces for loop in face.loops]
    coordinates = numpy.zeros((sum(len(loop) for loop in loops), 3))
    coordinates[:, :2] = numpy.concatenate(loops)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(coordinates, deep=1))
    sizes = numpy.array([len(loop) + 1 for loop in loops])
    starts = numpy.cumsum(sizes - 1) - (sizes - 1)
    connectivity = numpy.concatenate([numpy.append(numpy.arange(s, s + n - 1), s) for s, n in zip(starts, sizes)])
    lines = vtkCellArray()
    lines.SetData(numpy_to_vtkIdTypeArray(numpy.append(0, numpy.cumsum(sizes)).astype(numpy.int64), deep=1),
                  numpy_to_vtkIdTypeArray(connectivity.astype(numpy.int64), deep=1))
    face_id = numpy_to_vtkIdTypeArray(numpy.repeat(numpy.arange(len(faces)), [len(f.loops) for f in faces])
                                      .astype(numpy.int64), deep=1)
    face_id.SetName("FaceId")
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.SetLines(lines)
    polydata.GetCellData().AddArray(face_id)
    return polydata


class Pipeline:
    """The four stages chained, errors collected and warnings counted."""

    def __init__(self):
        self.marker = vtkConcavityMarker()
        self.marker.SetElementSize(ELEMENT_SIZE)
        self.diagram = vtkNotchDiagramBuilder()
        self.diagram.SetInputConnection(self.marker.GetOutputPort())
        self.partition = vtkVirtualFacePartitioner()
        self.partition.VerifyEveryPairOn()
        self.partition.SetInputConnection(self.diagram.GetOutputPort())
        self.mesher = vtkSubmapTFIMesher()
        self.mesher.ComputeQualityOff()  # measured here, independently
        self.mesher.SetInputConnection(self.partition.GetOutputPort())
        self.errors = ErrorLog(self.marker, self.diagram, self.partition, self.mesher)
        self.warnings = 0
        for algorithm in (self.marker, self.diagram, self.partition, self.mesher):
            algorithm.AddObserver("WarningEvent", self.count_warning)

    @calldata_type(VTK_STRING)
    def count_warning(self, caller, event, message):
        self.warnings += 1

    def run(self, faces):
        self.errors.messages.clear()
        self.marker.SetInputData(batch_input(faces))
        self.mesher.Update()
        return list(self.errors.messages)


def _per_polygon(polydata, values):
    """Sums of per-corner values over each polygon cell (values in connectivity order)."""
    offsets = vtk_to_numpy(polydata.GetPolys().GetOffsetsArray())
    return numpy.add.reduceat(values, offsets[:-1]) if len(offsets) > 1 else numpy.zeros(0)


def _polygon_edges(cells):
    """The cells' edges (a, b) in their order, from a vtkCellArray, and the cells' sizes."""
    offsets = vtk_to_numpy(cells.GetOffsetsArray())
    ids = vtk_to_numpy(cells.GetConnectivityArray()).astype(numpy.int64)  # keys multiply two ids
    following = numpy.arange(1, len(ids) + 1)
    following[offsets[1:] - 1] = offsets[:-1]  # each cell's last corner to its first
    return ids, ids[following]


def _loop_areas_by_face(marked, face_count):
    """Per face, the signed areas of stage 1's loops (closed polylines) summed."""
    ids, following = _polygon_edges(marked.GetLines())
    points = meshcheck.point_array(marked)
    offsets = vtk_to_numpy(marked.GetLines().GetOffsetsArray())
    terms = 0.5 * (points[ids, 0] * points[following, 1] - points[following, 0] * points[ids, 1])
    loop_areas = numpy.add.reduceat(terms, offsets[:-1])
    verts = marked.GetNumberOfVerts()  # the loops' cells follow the vertex cells
    face_of_line = vtk_to_numpy(marked.GetCellData().GetArray("FaceId"))[verts:]
    return numpy.bincount(face_of_line, weights=loop_areas, minlength=face_count)


def check_partition(pipeline, faces):
    """(index, invariant, detail) for each face whose virtual faces break a partition invariant."""
    partition = pipeline.partition.GetOutput()
    if not pipeline.partition.GetVerifyPartition() or not pipeline.partition.GetVerifyEveryPair():
        return [(0, "partition", "the partitioner's exact check is off")]
    points = meshcheck.point_array(partition)
    ids, following = _polygon_edges(partition.GetPolys())
    areas = _per_polygon(partition, 0.5 * (points[ids, 0] * points[following, 1] - points[following, 0] * points[ids, 1]))
    lines = partition.GetNumberOfVerts() + partition.GetNumberOfLines()
    face_of = vtk_to_numpy(partition.GetCellData().GetArray("FaceId"))[lines:]
    problems = [(int(f), "partition", "virtual face %d is not counter-clockwise" % k)
                for k, f in enumerate(face_of) if areas[k] <= 0.0]
    directed = ids * (len(points) + 1) + following
    if len(numpy.unique(directed)) != len(directed):
        problems.append((0, "partition", "an edge is walked twice the same way"))
    expected = _loop_areas_by_face(pipeline.marker.GetOutput(), len(faces))
    totals = numpy.bincount(face_of, weights=areas, minlength=len(faces))
    for index, face in enumerate(faces):
        if abs(totals[index] - expected[index]) > RELATIVE_TOLERANCE * face.area:
            problems.append((index, "partition", "virtual faces' area %.17g, stage 1's loops %.17g"
                             % (totals[index], expected[index])))
    return problems


def check_mesh(mesh, faces, feature_angle):
    """(index, invariant, detail) for each face whose mesh breaks a mesh invariant."""
    points = meshcheck.point_array(mesh)
    try:
        quads = meshcheck.quad_array(mesh)
    except ValueError as error:
        return [(0, "quads", str(error))]
    if not numpy.all(numpy.isfinite(points)):
        return [(0, "quads", "a node is not finite")]
    face_of = vtk_to_numpy(mesh.GetCellData().GetArray("FaceId"))
    problems = []
    edges = meshcheck.quad_edges(quads)
    if edges["overused"] or edges["misoriented"]:
        problems.append((0, "conforming", "%d edges in more than two quads, %d walked the same way by two"
                         % (edges["overused"], edges["misoriented"])))
    for name, values in (("vtkMeshQuality's", numpy.array(meshcheck.vtk_scaled_jacobians(mesh))),
                         ("around the face normal", meshcheck.min_scaled_jacobians(points, quads))):
        problems += [(int(face_of[k]), "inverted", "quad %d: scaled Jacobian %s %g" % (k, name, values[k]))
                     for k in numpy.nonzero(values <= 0.0)[0]]
    quad_areas = numpy.bincount(face_of, weights=meshcheck.signed_areas(points, quads), minlength=len(faces))
    boundary_face = face_of[edges["boundary_quads"]]
    order = numpy.argsort(boundary_face, kind="stable")
    split_at = numpy.searchsorted(boundary_face[order], numpy.arange(len(faces) + 1))
    plane = points[:, :2]
    for index, face in enumerate(faces):
        boundary = edges["boundary"][order[split_at[index]:split_at[index + 1]]]
        if len(boundary) == 0:
            problems.append((index, "quads", "no quad"))
            continue
        problems += [(index,) + problem for problem in _face_problems(face, plane, boundary, quad_areas[index],
                                                                      feature_angle)]
    return problems


def _face_problems(face, plane, boundary, quad_area, feature_angle):
    size, area = face.size, face.area
    walk = meshcheck.boundary_walk(plane, boundary, face.loops)
    problems = []
    if walk["distance"] > RELATIVE_TOLERANCE * size:
        problems.append(("on-boundary", "a boundary node %g off the input boundary" % walk["distance"]))
    windings = walk["windings"]
    if walk["split_edges"] or any(abs(w - 1.0) > RELATIVE_TOLERANCE for w in windings):
        problems.append(("conforming", "the boundary edges walk the loops %s times (%d edges join two loops)"
                         % (", ".join("%.12g" % w for w in windings), walk["split_edges"])))
    if abs(walk["walked_area"] - area) > RELATIVE_TOLERANCE * area:
        problems.append(("conforming", "the boundary walk encloses %.17g, the face %.17g"
                         % (walk["walked_area"], area)))
    nodes = plane[numpy.unique(boundary)]
    corners = face.corners(feature_angle)
    if len(corners):
        gaps = numpy.linalg.norm(corners[:, None, :] - nodes[None], axis=2).min(axis=1)
        if gaps.max() > RELATIVE_TOLERANCE * size:
            problems.append(("corner", "input corner %s is no mesh node (nearest %g away)"
                             % (corners[gaps.argmax()], gaps.max())))
    # The input points' distance from the mesh's boundary bounds what chords cut off.
    inputs = numpy.concatenate(face.loops)
    off = meshcheck.nearest_on_segments(inputs, plane[boundary[:, 0]], plane[boundary[:, 1]])[3].max()
    allowed = RELATIVE_TOLERANCE * area + (face.perimeter * off if off > RELATIVE_TOLERANCE * size else 0.0)
    if abs(quad_area - area) > allowed:
        problems.append(("area", "the quads' area %.17g, the face's %.17g (%g allowed)" % (quad_area, area, allowed)))
    return problems


def run(count, seed, batch, workers, out=sys.stdout):
    """Meshes and checks `count` faces, their batches shared by `workers` processes; returns
    the failures, {"label@x,y": {invariant: detail}}."""
    every = list(labels(count, seed))
    batches = [every[first:first + batch] for first in range(0, count, batch)]
    failures, quads, warnings = {}, 0, 0
    start = time.time()
    # Forked workers, each with its own four filters sharing the cores: a batch's faces are
    # made and checked in Python on one core, half the time of a batch with the filters.
    threads = max(1, (os.cpu_count() or 1) // workers)
    pool = multiprocessing.get_context("fork").Pool(min(workers, len(batches)), _start_worker, (threads,))
    try:
        for batch_failures, batch_quads, batch_warnings in pool.imap(_run_batch, batches):
            for name, broken in batch_failures.items():
                for invariant, detail in broken.items():
                    failures.setdefault(name, {}).setdefault(invariant, detail)
            quads += batch_quads
            warnings += batch_warnings
    finally:
        pool.close()  # the workers end when done (terminating them makes VTK log SIGTERM)
        pool.join()
    out.write("%d faces (%s; half with holes), %d quads, seed %d: %d failing, %d stage warnings, %.1f s\n"
              % (count, ", ".join(sorted(face_families.FAMILIES)), quads, seed, len(failures), warnings,
                 time.time() - start))
    return failures


#: A worker's four filters (_start_worker).
_worker_pipeline = None


def _start_worker(threads):
    global _worker_pipeline
    _worker_pipeline = Pipeline()
    for stage in (_worker_pipeline.diagram, _worker_pipeline.partition, _worker_pipeline.mesher):
        stage.SetNumberOfThreads(threads)


def _run_batch(batch_labels):
    """Meshes and checks one batch of faces in a worker: (failures, quads, stage warnings)."""
    pipeline = _worker_pipeline
    warnings_before = pipeline.warnings
    feature_angle = pipeline.marker.GetFeatureAngle()
    faces = [Face(label) for label in batch_labels]
    place_in_rows(faces)
    problems = []
    kept = list(range(len(faces)))
    if pipeline.run(faces):
        problems = _isolate(pipeline, faces)
        # The others again, without the faces that fail alone, to be checked as well.
        kept = [k for k in kept if k not in {index for index, _, _ in problems}]
        if pipeline.run([faces[k] for k in kept]):
            problems.append((kept[0], "error", "the batch fails without its failing faces"))
            kept = []
    quads = 0
    if kept:
        quads = pipeline.mesher.GetOutput().GetNumberOfPolys()
        kept_faces = [faces[k] for k in kept]
        problems += [(kept[index], invariant, detail) for index, invariant, detail in
                     check_partition(pipeline, kept_faces) + check_mesh(pipeline.mesher.GetOutput(), kept_faces,
                                                                         feature_angle)]
    failures = {}
    for index, invariant, detail in problems:
        failures.setdefault(faces[index].name(), {}).setdefault(invariant, detail)
    return failures, quads, pipeline.warnings - warnings_before


def _isolate(pipeline, faces):
    """The faces of a batch that failed, each rerun alone where it lies: (index, "error", message)."""
    return [(index, "error", errors[0]) for index, face in enumerate(faces) for errors in [pipeline.run([face])]
            if errors] or [(0, "error", "the batch fails, no face alone")]


def show(name):
    """Runs one face, named label@x,y, and prints its loops and what fails."""
    label, _, at = name.partition("@")
    face = Face(label)
    face.place(tuple(float(c) for c in at.split(",")) if at else (0.0, 0.0))
    for k, loop in enumerate(face.loops):
        print("loop %d: %s" % (k, numpy.array2string(loop, precision=17, separator=", ", threshold=100000)))
    pipeline = Pipeline()
    errors = pipeline.run([face])
    problems = ["error: " + e for e in errors] or [
        "%s: %s" % problem[1:] for problem in check_partition(pipeline, [face])
        + check_mesh(pipeline.mesher.GetOutput(), [face], pipeline.marker.GetFeatureAngle())]
    print("\n".join(problems) if problems else "no failure")
    return not problems


def read_known(path):
    """The known failures file: per line, a face's name and the invariant it breaks."""
    with open(path) as known:
        return {tuple(line.split()) for line in known if line.strip() and not line.startswith("#")}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--faces", type=int, default=10000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--batch", type=int, default=1000, help="faces per input (one run of the four stages)")
    parser.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                        help="processes sharing the batches (default: one per core)")
    parser.add_argument("--face", help="rerun one face by its name (label@x,y)")
    parser.add_argument("--known", help="a file of known failures: fail on any other, and on any of them that passes")
    parser.add_argument("--write-known", help="write the failures found to this file")
    args = parser.parse_args()
    if args.face:
        return 0 if show(args.face) else 1
    failures = run(args.faces, args.seed, args.batch, args.workers)
    found = {(name, invariant) for name, broken in failures.items() for invariant in broken}
    if args.write_known:
        with open(args.write_known, "w") as known:
            known.write(KNOWN_HEADER % (args.faces, args.seed))
            known.writelines("%s %s\n" % pair for pair in sorted(found))
    known = read_known(args.known) if args.known else set()
    for name, invariant in sorted(found - known)[:50]:
        print("FAIL %s %s: %s" % (name, invariant, failures[name][invariant]))
    for name, invariant in sorted(known - found)[:50]:
        print("FAIL %s %s: listed as a known failure, but it passes: update %s" % (name, invariant, args.known))
    by_invariant = Counter(invariant for _, invariant in found)
    print("failures by invariant: %s; %d known, %d new, %d known that pass"
          % (dict(sorted(by_invariant.items())), len(found & known), len(found - known), len(known - found)))
    return 1 if found != known else 0


KNOWN_HEADER = """# Known failures of test_property_faces.py --faces %d --seed %d: a face (label@x,y) and
# the invariant it breaks, one a line (docs/ROBUSTNESS.md says which bug each is). The test
# fails on a failure not listed here and on a listed one that passes.
"""


if __name__ == "__main__":
    sys.exit(main())
