# SPDX-License-Identifier: GPL-3.0-or-later
"""Gmsh's quad mesh of one planar face, for bench/compare_gmsh.py. Needs only the gmsh
module (Debian's python3-gmsh, for /usr/bin/python3, which pvpython also runs), no VTK, so
that it runs the same in pvpython's process and in a plain python3 child.

The face is given as loops of points; the largest loop (by area) is the outer one and the
others are its holes. Every point is a Gmsh point and every segment a Gmsh line (the
built-in "geo" kernel), so that Gmsh sees exactly the input's facets, as our filters do.

As a script, it reads one request as JSON on standard input (the keyword arguments of
mesh_face) and writes the result as JSON on standard output:

    echo '{"loops": [[[0,0,0],[4,0,0],[4,3,0],[0,3,0]]], "element_size": 1,
           "recombination_algorithm": 1}' | /usr/bin/python3 bench/gmsh_face.py"""
import json
import math
import statistics
import sys
import time

import gmsh

#: Gmsh's element types: 3-node triangle and 4-node quadrangle.
GMSH_TRIANGLE, GMSH_QUAD = 2, 3
#: Frontal-Delaunay for quads.
FRONTAL_DELAUNAY_FOR_QUADS = 8
#: Mesh.RecombinationAlgorithm values: the names Gmsh's documentation gives them.
RECOMBINATION_ALGORITHMS = {0: "simple", 1: "blossom", 2: "simple full-quad", 3: "blossom full-quad"}


def _loop_area(loop):
    """The area of the polygon through the points (the length of its Newell vector / 2)."""
    x = y = z = 0.0
    for k, here in enumerate(loop):
        after = loop[(k + 1) % len(loop)]
        x += (here[1] - after[1]) * (here[2] + after[2])
        y += (here[2] - after[2]) * (here[0] + after[0])
        z += (here[0] - after[0]) * (here[1] + after[1])
    return 0.5 * (x * x + y * y + z * z) ** 0.5


def outer_first(loops):
    """The loops with the largest first: the outer loop, then the holes in their order."""
    outer = max(range(len(loops)), key=lambda k: _loop_area(loops[k]))
    return [loops[outer]] + [loop for k, loop in enumerate(loops) if k != outer]


def _turn_degrees(before, here, after):
    """How far the boundary turns at `here` (0 where it runs straight on)."""
    a = [here[c] - before[c] for c in range(3)]
    b = [after[c] - here[c] for c in range(3)]
    dot = sum(a[c] * b[c] for c in range(3))
    norm = (sum(x * x for x in a) * sum(x * x for x in b)) ** 0.5
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / norm)))) if norm > 0.0 else 0.0


def _corner_runs(loop, corner_turn):
    """The loop's segments (by index) in runs between its corners, the points where it
    turns by more than corner_turn degrees; a loop with fewer than two corners (a circle) in
    four runs."""
    n = len(loop)
    corners = [k for k in range(n) if _turn_degrees(loop[k - 1], loop[k], loop[(k + 1) % n]) > corner_turn]
    if len(corners) < 2:
        corners = [k * n // 4 for k in range(4)]
    return [[(corners[j] + s) % n for s in range((corners[(j + 1) % len(corners)] - corners[j]) % n or n)]
            for j in range(len(corners))]


def _build_face(loops, element_size, spline_corner_turn=None):
    """Points, curves, curve loops and one plane surface with holes, in the current model:
    each input segment a line, or with spline_corner_turn, each run of segments between two
    corners one spline through its points, which Gmsh meshes as one curve, placing its
    boundary nodes along it as it likes (as ours do along the input) instead of on every
    input point. (Gmsh 4.8.4's compound curves leave the input points in place.)"""
    curve_loops = []
    for loop in outer_first(loops):
        points = [gmsh.model.geo.addPoint(p[0], p[1], p[2], element_size) for p in loop]
        if spline_corner_turn is None:
            curves = [gmsh.model.geo.addLine(points[k], points[(k + 1) % len(points)]) for k in range(len(points))]
        else:
            curves = []
            for run in _corner_runs(loop, spline_corner_turn):
                ends = [points[k] for k in run] + [points[(run[-1] + 1) % len(points)]]
                curves.append(gmsh.model.geo.addLine(*ends) if len(ends) == 2 else gmsh.model.geo.addSpline(ends))
        curve_loops.append(gmsh.model.geo.addCurveLoop(curves))
    surface = gmsh.model.geo.addPlaneSurface(curve_loops)
    gmsh.model.geo.synchronize()
    return surface


def _mesh_elements():
    """The current 2D mesh: node coordinates (only the nodes the elements use, renumbered
    from 0), quads and triangles as lists of those indices."""
    node_tags, coordinates, _ = gmsh.model.mesh.getNodes()
    position = {int(tag): k for k, tag in enumerate(node_tags)}
    index, nodes = {}, []

    def renumbered(tag):
        if tag not in index:
            index[tag] = len(nodes)
            k = position[tag]
            nodes.append([float(coordinates[3 * k + c]) for c in range(3)])
        return index[tag]

    quads, triangles, others = [], [], 0
    types, _, element_nodes = gmsh.model.mesh.getElements(2)
    for element_type, tags in zip(types, element_nodes):
        tags = [int(t) for t in tags]
        size = {GMSH_TRIANGLE: 3, GMSH_QUAD: 4}.get(int(element_type))
        if size is None:
            _, _, _, count, _, _ = gmsh.model.mesh.getElementProperties(element_type)
            others += len(tags) // count
            continue
        cells = quads if size == 4 else triangles
        for k in range(0, len(tags), size):
            cells.append([renumbered(t) for t in tags[k:k + size]])
    return nodes, quads, triangles, others


def mesh_face(loops, element_size, recombination_algorithm, cross_field_closest_point=0, repeat=3,
              spline_corner_turn=None):
    """Meshes the face with Mesh.Algorithm 8, Mesh.RecombineAll 1, the given
    Mesh.RecombinationAlgorithm and Mesh.MeshSizeMin = Mesh.MeshSizeMax = element_size,
    `repeat` times (the mesh cleared in between). cross_field_closest_point sets
    Mesh.CrossFieldClosestPoint; None leaves Gmsh's default (1, with which Gmsh 4.8.4's
    Algorithm 8 dies of a segmentation fault). spline_corner_turn: see _build_face.

    Returns a dict: nodes ([x, y, z] each), quads and triangles (node indices), other_elements
    (a count), seconds (wall time of each generate(2)), median_seconds, errors (Gmsh's error
    messages), counts_per_run (quads and triangles of each run, to see they repeat) and
    gmsh_version."""
    gmsh.initialize(readConfigFiles=False)
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.logger.start()
        gmsh.model.add("face")
        _build_face(loops, element_size, spline_corner_turn)
        gmsh.option.setNumber("Mesh.Algorithm", FRONTAL_DELAUNAY_FOR_QUADS)
        gmsh.option.setNumber("Mesh.RecombineAll", 1)
        gmsh.option.setNumber("Mesh.RecombinationAlgorithm", recombination_algorithm)
        gmsh.option.setNumber("Mesh.MeshSizeMin", element_size)
        gmsh.option.setNumber("Mesh.MeshSizeMax", element_size)
        if cross_field_closest_point is not None:
            gmsh.option.setNumber("Mesh.CrossFieldClosestPoint", cross_field_closest_point)
        seconds, errors, counts = [], [], []
        for _ in range(repeat):
            gmsh.model.mesh.clear()
            start = time.perf_counter()
            try:
                gmsh.model.mesh.generate(2)
            except Exception as error:  # Gmsh's API raises on the errors it reports
                errors.append(str(error))
            seconds.append(time.perf_counter() - start)
            nodes, quads, triangles, others = _mesh_elements()
            counts.append([len(quads), len(triangles)])
        errors += [line for line in gmsh.logger.get() if line.startswith("Error")]
        version = gmsh.option.getString("General.Version")
    finally:
        gmsh.logger.stop()
        gmsh.finalize()
    return {"nodes": nodes, "quads": quads, "triangles": triangles, "other_elements": others,
            "seconds": seconds, "median_seconds": statistics.median(seconds),
            "errors": sorted(set(errors)), "counts_per_run": counts, "gmsh_version": version}


if __name__ == "__main__":
    json.dump(mesh_face(**json.load(sys.stdin)), sys.stdout)
