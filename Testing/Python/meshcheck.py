# SPDX-License-Identifier: GPL-3.0-or-later
"""Independent checks of a planar quad mesh: a vtkPolyData whose polygon cells (quads,
and perhaps triangles) lie in one plane and share point ids where they meet.

Every function computes and returns; the tests assert. Nothing here comes from the
plugin: only vtkmodules (vtkMeshQuality, for the reference scaled Jacobian) and the
standard library, so the checks judge the stage-4 mesher and Gmsh by the same rules.

Conventions:
- The face normal is the unit sum of the cells' Newell vectors (twice their vector areas),
  so it follows the orientation of most of the area: a mesh whose cells all run clockwise
  around +z has the normal -z, and its cells count as well oriented.
- An interior angle is measured in the plane, counter-clockwise around the face normal from
  the next corner round to the previous one: 90 at a square's corners, above 180 at a
  reflex corner, and 360 minus the angle for a cell that runs against the face normal.
- Tolerances are relative to the mesh size, the mean length of the cells' edges.
- Only points that some cell uses are counted; lines and vertices in the mesh are ignored."""
import math
from collections import defaultdict

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList
from vtkmodules.vtkFiltersVerdict import vtkMeshQuality

#: A corner within this many degrees of 90 counts as right in `angles`.
RIGHT_ANGLE_TOLERANCE = 5.0
#: Distances below this fraction of the mesh size count as zero.
RELATIVE_TOLERANCE = 1e-6


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _length(a):
    return math.sqrt(_dot(a, a))


def _newell_vector(corners):
    """Twice the vector area of the polygon through the corners (Newell's method)."""
    x = y = z = 0.0
    for k, here in enumerate(corners):
        after = corners[(k + 1) % len(corners)]
        x += (here[1] - after[1]) * (here[2] + after[2])
        y += (here[2] - after[2]) * (here[0] + after[0])
        z += (here[0] - after[0]) * (here[1] + after[1])
    return (x, y, z)


def cells(mesh):
    """The point ids of each polygon cell, in the mesh's order of polygons."""
    result, polys, ids = [], mesh.GetPolys(), vtkIdList()
    polys.InitTraversal()
    while polys.GetNextCell(ids):
        result.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    return result


def _coordinates(mesh):
    return [mesh.GetPoint(i) for i in range(mesh.GetNumberOfPoints())]


def _cell_edges(cell):
    """The cell's directed edges (a, b), in its order."""
    return [(cell[k], cell[(k + 1) % len(cell)]) for k in range(len(cell))]


def used_points(mesh):
    """The sorted ids of the points that some cell uses."""
    return sorted({i for cell in cells(mesh) for i in cell})


def face_normal(mesh):
    """The unit sum of the cells' Newell vectors (see the module's conventions)."""
    points = _coordinates(mesh)
    total = [0.0, 0.0, 0.0]
    for cell in cells(mesh):
        vector = _newell_vector([points[i] for i in cell])
        total = [total[0] + vector[0], total[1] + vector[1], total[2] + vector[2]]
    size = _length(total)
    if size == 0.0:
        raise ValueError("the mesh has no area, so no face normal")
    return (total[0] / size, total[1] / size, total[2] / size)


def mesh_size(mesh):
    """The mean length of the cells' edges (each undirected edge once)."""
    points = _coordinates(mesh)
    edges = {tuple(sorted(edge)) for cell in cells(mesh) for edge in _cell_edges(cell)}
    if not edges:
        return 0.0
    return sum(_length(_sub(points[a], points[b])) for a, b in edges) / len(edges)


def _edge_uses(mesh):
    """Each undirected edge (low id, high id) with the directed uses (a, b) of the cells."""
    uses = defaultdict(list)
    for cell in cells(mesh):
        for a, b in _cell_edges(cell):
            uses[(min(a, b), max(a, b))].append((a, b))
    return uses


def _plane_axes(normal):
    """Two unit vectors that, with the normal, make an orthonormal basis."""
    helper = (1.0, 0.0, 0.0) if abs(normal[0]) < 0.9 else (0.0, 1.0, 0.0)
    u = _cross(normal, helper)
    u = tuple(c / _length(u) for c in u)
    return u, _cross(normal, u)


class _PointHash:
    """The used points, bucketed on a square grid in the face's plane."""

    def __init__(self, points, ids, normal, spacing):
        self.points, self.spacing = points, spacing
        self.u, self.v = _plane_axes(normal)
        self.buckets = defaultdict(list)
        for i in ids:
            self.buckets[self.key(points[i])].append(i)

    def plane(self, point):
        return _dot(point, self.u), _dot(point, self.v)

    def key(self, point):
        x, y = self.plane(point)
        return (math.floor(x / self.spacing), math.floor(y / self.spacing))

    def near_box(self, low, high):
        """The ids in the buckets that meet the box of plane coordinates [low, high]."""
        i0, j0 = math.floor(low[0] / self.spacing), math.floor(low[1] / self.spacing)
        i1, j1 = math.floor(high[0] / self.spacing), math.floor(high[1] / self.spacing)
        if (i1 - i0 + 1) * (j1 - j0 + 1) > len(self.buckets):
            keys = [k for k in self.buckets if i0 <= k[0] <= i1 and j0 <= k[1] <= j1]
        else:
            keys = [(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]
        return [i for key in keys for i in self.buckets.get(key, ())]


def conformity(mesh, relative_tolerance=RELATIVE_TOLERANCE):
    """How the cells meet. Returns a dict:

    - interior_edges: undirected edges (low id, high id) used by exactly two cells;
    - boundary_edges: edges used by one cell;
    - overused_edges: edges used by more than two cells;
    - misoriented_edges: interior edges that both cells walk the same way (a cell turned over);
    - hanging: (point id, edge) for every used point that lies strictly inside an edge of a
      cell that does not have it as a corner (farther than the tolerance from the edge's
      ends and nearer than it to the edge); hanging_nodes: their point ids, sorted;
    - duplicate_points: pairs (i, j), i < j, of used points within the tolerance of each
      other (shared coordinates under two ids make cells look apart when they touch);
    - tolerance: relative_tolerance times the mesh size;
    - conforming: no overused edge, no hanging node and no duplicate point."""
    points = _coordinates(mesh)
    uses = _edge_uses(mesh)
    interior = sorted(e for e, u in uses.items() if len(u) == 2)
    boundary = sorted(e for e, u in uses.items() if len(u) == 1)
    overused = sorted(e for e, u in uses.items() if len(u) > 2)
    misoriented = [e for e in interior if uses[e][0] == uses[e][1]]
    ids = used_points(mesh)
    size = mesh_size(mesh)
    tolerance = relative_tolerance * size
    hanging, duplicates = [], []
    if ids:
        grid = _PointHash(points, ids, face_normal(mesh), size or 1.0)
        for a, b in sorted(uses):
            start, end = points[a], points[b]
            along = _sub(end, start)
            length = _length(along)
            if length <= 2.0 * tolerance:
                continue
            (xa, ya), (xb, yb) = grid.plane(start), grid.plane(end)
            low = (min(xa, xb) - tolerance, min(ya, yb) - tolerance)
            high = (max(xa, xb) + tolerance, max(ya, yb) + tolerance)
            for i in grid.near_box(low, high):
                if i in (a, b):
                    continue
                offset = _sub(points[i], start)
                position = _dot(offset, along) / length  # distance from start along the edge
                if position <= tolerance or position >= length - tolerance:
                    continue
                foot = tuple(start[k] + along[k] * position / length for k in range(3))
                if _length(_sub(points[i], foot)) <= tolerance:
                    hanging.append((i, (a, b)))
        for i in ids:
            x, y = grid.plane(points[i])
            for j in grid.near_box((x - tolerance, y - tolerance), (x + tolerance, y + tolerance)):
                if j > i and _length(_sub(points[i], points[j])) <= tolerance:
                    duplicates.append((i, j))
    hanging_nodes = sorted({i for i, _ in hanging})
    return {
        "interior_edges": interior,
        "boundary_edges": boundary,
        "overused_edges": overused,
        "misoriented_edges": misoriented,
        "hanging": hanging,
        "hanging_nodes": hanging_nodes,
        "duplicate_points": sorted(duplicates),
        "tolerance": tolerance,
        "conforming": not overused and not hanging_nodes and not duplicates,
    }


def _interior_angle(previous, here, following, normal):
    """Degrees in [0, 360), counter-clockwise around the normal from `following` to `previous`."""
    forward, backward = _sub(following, here), _sub(previous, here)
    return math.degrees(math.atan2(_dot(_cross(forward, backward), normal), _dot(forward, backward))) % 360.0


def angles(mesh, normal=None):
    """The interior angles of every quad (see the module's conventions). Returns a dict:

    - per_quad: (cell index, [four angles in degrees]) in cell order;
    - max_deviation: the largest |angle - 90| over all quads (None without quads);
    - percent_within_5: the percentage of quads whose largest |angle - 90| is at most 5
      degrees (None without quads)."""
    normal = normal or face_normal(mesh)
    points = _coordinates(mesh)
    per_quad = []
    for index, cell in enumerate(cells(mesh)):
        if len(cell) != 4:
            continue
        corners = [points[i] for i in cell]
        per_quad.append((index, [_interior_angle(corners[k - 1], corners[k], corners[(k + 1) % 4], normal)
                                 for k in range(4)]))
    if not per_quad:
        return {"per_quad": [], "max_deviation": None, "percent_within_5": None}
    deviations = [max(abs(a - 90.0) for a in quad) for _, quad in per_quad]
    within = sum(1 for d in deviations if d <= RIGHT_ANGLE_TOLERANCE + 1e-9)
    return {"per_quad": per_quad, "max_deviation": max(deviations),
            "percent_within_5": 100.0 * within / len(per_quad)}


def vtk_scaled_jacobians(mesh):
    """vtkMeshQuality's scaled Jacobian of each polygon cell, in cell order."""
    quality = vtkMeshQuality()
    quality.SetInputData(mesh)
    quality.SetQuadQualityMeasureToScaledJacobian()
    quality.SetTriangleQualityMeasureToScaledJacobian()
    quality.Update()
    values = quality.GetOutput().GetCellData().GetArray("Quality")
    first = mesh.GetNumberOfVerts() + mesh.GetNumberOfLines()  # polygons follow these ids
    return vtk_to_numpy(values)[first:first + mesh.GetNumberOfPolys()].tolist()


def min_scaled_jacobians(points, polygons, normal=(0.0, 0.0, 1.0)):
    """Per polygon (an m x n array of point ids into the N x 3 `points`, all of n corners),
    the minimum over its corners of cross(e1, e2) . n / (|e1| |e2|), e1 to the next corner,
    e2 to the previous: negative at a corner turned over against the normal."""
    here = points[polygons]
    forward = numpy.roll(here, -1, axis=1) - here
    backward = numpy.roll(here, 1, axis=1) - here
    lengths = numpy.linalg.norm(forward, axis=2) * numpy.linalg.norm(backward, axis=2)
    turns = numpy.cross(forward, backward) @ numpy.asarray(normal)
    values = numpy.divide(turns, lengths, out=numpy.zeros_like(turns), where=lengths > 0.0)
    return values.min(axis=1)


def scaled_jacobian(mesh, normal=None):
    """The minimum scaled Jacobian of every polygon cell, twice. Returns a dict:

    - vtk: vtkMeshQuality's (Verdict's) value per cell, in cell order;
    - face_normal: the recomputation, the minimum over the corners of
      cross(e1, e2) . n / (|e1| |e2|) with n the face normal, times 2/sqrt(3) for
      triangles (Verdict's scaling, 1 for an equilateral triangle);
    - min_vtk, min_face_normal: their minimums (None without cells).

    The two agree on cells that run the face normal's way. They differ where a cell runs
    against it: Verdict measures a quad against its own centre normal and a triangle by the
    length of its cross product, so a cell turned over stays positive there, and only the
    recomputation goes to -1."""
    normal = normal or face_normal(mesh)
    points = point_array(mesh)
    every_cell = cells(mesh)
    ours = numpy.zeros(len(every_cell))
    for n in {len(cell) for cell in every_cell}:
        which = [k for k, cell in enumerate(every_cell) if len(cell) == n]
        values = min_scaled_jacobians(points, numpy.array([every_cell[k] for k in which]), normal)
        ours[which] = values * 2.0 / math.sqrt(3.0) if n == 3 else values
    theirs = vtk_scaled_jacobians(mesh)
    return {"vtk": theirs, "face_normal": ours.tolist(),
            "min_vtk": min(theirs) if theirs else None,
            "min_face_normal": float(ours.min()) if len(ours) else None}


def boundary_points(mesh):
    """The sorted ids of the points on an edge that one cell uses."""
    return sorted({i for e, u in _edge_uses(mesh).items() if len(u) == 1 for i in e})


def irregular_interior_nodes(mesh):
    """Interior nodes (used points on no edge that one cell uses) whose valence (the number
    of distinct edges at them) is not 4. Returns a dict: nodes (their ids), count,
    interior (the number of interior nodes) and percent (of the interior nodes; None
    without interior nodes)."""
    uses = _edge_uses(mesh)
    valence = defaultdict(int)
    for a, b in uses:
        valence[a] += 1
        valence[b] += 1
    on_boundary = set(boundary_points(mesh))
    interior = [i for i in used_points(mesh) if i not in on_boundary]
    irregular = [i for i in interior if valence[i] != 4]
    return {"nodes": irregular, "count": len(irregular), "interior": len(interior),
            "percent": 100.0 * len(irregular) / len(interior) if interior else None}


def area(mesh):
    """The sum of the cells' areas."""
    points = _coordinates(mesh)
    return sum(0.5 * _length(_newell_vector([points[i] for i in cell])) for cell in cells(mesh))


def boundary_loops(mesh, normal=None):
    """The edges that one cell uses, chained into loops the way their cells walk them.
    Returns a dict:

    - loops: each a list of point ids (the first not repeated at the end);
    - signed_areas: the area of the polygon through each loop, positive when it runs
      counter-clockwise around the face normal (the outer loop of a well-oriented mesh;
      its holes are negative, and the areas sum to the mesh's);
    - open_chains: chains that stopped at a point with no edge on (a boundary edge used in
      the other direction elsewhere, as where a cell is turned over)."""
    normal = normal or face_normal(mesh)
    points = _coordinates(mesh)
    onward = defaultdict(list)
    for e, u in sorted(_edge_uses(mesh).items()):
        if len(u) == 1:
            a, b = u[0]
            onward[a].append(b)
    loops, open_chains = [], []
    for start in sorted(onward):
        while onward[start]:
            chain, here = [start], onward[start].pop(0)
            while here != start and onward[here]:
                chain.append(here)
                here = onward[here].pop(0)
            (loops if here == start else open_chains).append(chain if here == start else chain + [here])
    signed = [0.5 * _dot(_newell_vector([points[i] for i in loop]), normal) for loop in loops]
    return {"loops": loops, "signed_areas": signed, "open_chains": open_chains}


def _segments(polydata):
    """The straight segments of the lines, polylines and polygons of a vtkPolyData."""
    segments, ids = [], vtkIdList()
    for cellarray, closed in ((polydata.GetLines(), False), (polydata.GetPolys(), True)):
        cellarray.InitTraversal()
        while cellarray.GetNextCell(ids):
            chain = [polydata.GetPoint(ids.GetId(k)) for k in range(ids.GetNumberOfIds())]
            if closed:
                chain.append(chain[0])
            segments.extend(zip(chain[:-1], chain[1:]))
    return segments


def _distance_to_segment(point, start, end):
    along = _sub(end, start)
    squared = _dot(along, along)
    t = 0.0 if squared == 0.0 else max(0.0, min(1.0, _dot(_sub(point, start), along) / squared))
    return _length(_sub(point, tuple(start[k] + t * along[k] for k in range(3))))


def distance_to_polyline(points, loops_polydata):
    """For each point (coordinate triples, or a vtkPoints), the distance to the nearest
    segment of the lines, polylines and polygons of `loops_polydata` (the input face's
    boundary). Brute force: points times segments."""
    if hasattr(points, "GetNumberOfPoints"):
        points = [points.GetPoint(i) for i in range(points.GetNumberOfPoints())]
    segments = _segments(loops_polydata)
    if not segments:
        raise ValueError("the polydata has no line, polyline or polygon")
    return [min(_distance_to_segment(p, a, b) for a, b in segments) for p in points]


def summary(mesh, face=None, relative_tolerance=RELATIVE_TOLERANCE):
    """All of the checks in one dict. With the input face (its loops as a vtkPolyData),
    also the largest distance of a boundary node to the face's boundary."""
    every_cell = cells(mesh)
    normal = face_normal(mesh)
    joints = conformity(mesh, relative_tolerance)
    corners = angles(mesh, normal)
    jacobians = scaled_jacobian(mesh, normal)
    irregular = irregular_interior_nodes(mesh)
    loops = boundary_loops(mesh, normal)
    result = {
        "points": len(used_points(mesh)),
        "quads": sum(1 for c in every_cell if len(c) == 4),
        "triangles": sum(1 for c in every_cell if len(c) == 3),
        "other_cells": sum(1 for c in every_cell if len(c) not in (3, 4)),
        "percent_quads_within_5_degrees": corners["percent_within_5"],
        "max_angle_deviation": corners["max_deviation"],
        "min_scaled_jacobian": jacobians["min_face_normal"],
        "min_scaled_jacobian_vtk": jacobians["min_vtk"],
        "cells_with_negative_jacobian": sum(1 for value in jacobians["face_normal"] if value < 0.0),
        "interior_nodes": irregular["interior"],
        "irregular_interior_nodes": irregular["count"],
        "percent_irregular_interior_nodes": irregular["percent"],
        "boundary_edges": len(joints["boundary_edges"]),
        "overused_edges": len(joints["overused_edges"]),
        "misoriented_edges": len(joints["misoriented_edges"]),
        "hanging_nodes": len(joints["hanging_nodes"]),
        "duplicate_points": len(joints["duplicate_points"]),
        "conforming": joints["conforming"],
        "area": area(mesh),
        "boundary_loops": len(loops["loops"]),
        "boundary_loop_area": sum(loops["signed_areas"]),
        "open_boundary_chains": len(loops["open_chains"]),
        "mesh_size": mesh_size(mesh),
    }
    if face is not None:
        nodes = [mesh.GetPoint(i) for i in boundary_points(mesh)]
        result["max_boundary_distance"] = max(distance_to_polyline(nodes, face)) if nodes else None
    return result


# Whole-mesh checks in numpy, for meshes of many faces (the property tests mesh thousands of
# faces in one vtkPolyData): the same rules as above, without a Python loop over cells.


def point_array(mesh):
    """The mesh's points as an N x 3 array."""
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(float) if mesh.GetPoints() else numpy.zeros((0, 3))


def quad_array(mesh):
    """The polygon cells as an M x 4 array of point ids; ValueError when one is not a quad."""
    polys = mesh.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    if numpy.any(numpy.diff(offsets) != 4):
        raise ValueError("a polygon cell is not a quad")
    return vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 4)


def quad_edges(quads):
    """How the quads meet, from their edges (an M x 4 array of point ids). Returns a dict:

    - boundary: the edges one quad uses, K x 2, as that quad walks them;
    - boundary_quads: the index of that quad, per boundary edge;
    - overused: how many edges more than two quads use;
    - misoriented: how many edges two quads walk the same way (one of them turned over)."""
    quads = quads.astype(numpy.int64)  # VTK may store 32-bit ids; the edge keys multiply two
    starts, ends = quads.reshape(-1), numpy.roll(quads, -1, axis=1).reshape(-1)
    low, high = numpy.minimum(starts, ends), numpy.maximum(starts, ends)
    _, edge, uses = numpy.unique(low * (quads.max(initial=0) + 1) + high, return_inverse=True,
                                 return_counts=True)
    # Two walks of one edge in opposite directions cancel: +1 one way, -1 the other.
    direction = numpy.bincount(edge, weights=numpy.where(starts < ends, 1.0, -1.0))
    once = uses[edge] == 1
    return {"boundary": numpy.stack([starts[once], ends[once]], axis=1),
            "boundary_quads": numpy.nonzero(once)[0] // 4,
            "overused": int(numpy.sum(uses > 2)),
            "misoriented": int(numpy.sum((uses == 2) & (direction != 0.0)))}


def signed_areas(points, quads, normal=(0.0, 0.0, 1.0)):
    """Each quad's area, positive when it runs counter-clockwise around the normal."""
    corners = points[quads]
    return 0.5 * numpy.cross(corners, numpy.roll(corners, -1, axis=1)).sum(axis=1) @ numpy.asarray(normal)


def _cross2(a, b):
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def nearest_on_segments(points, starts, ends):
    """For each point (n x 2), the nearest of the segments (s x 2 starts and ends): its
    index, the fraction along it of the foot, the foot and the distance."""
    along = ends - starts
    squared = numpy.maximum((along * along).sum(axis=1), numpy.finfo(float).tiny)
    dx = points[:, None, 0] - starts[None, :, 0]
    dy = points[:, None, 1] - starts[None, :, 1]
    t = numpy.clip((dx * along[:, 0] + dy * along[:, 1]) / squared, 0.0, 1.0)
    gaps = (dx - t * along[:, 0]) ** 2 + (dy - t * along[:, 1]) ** 2
    nearest = gaps.argmin(axis=1)
    rows = numpy.arange(len(points))
    t = t[rows, nearest]
    feet = starts[nearest] + t[:, None] * along[nearest]
    return nearest, t, feet, numpy.sqrt(gaps[rows, nearest])


def boundary_walk(nodes, edges, loops):
    """How a face's boundary edges walk its input loops, in the face's plane. `nodes`: n x 2
    coordinates; `edges`: k x 2 ids into them, each edge as its cell walks it; `loops`: the
    input loops, each an m x 2 array of its points (the closing point not repeated).
    Each edge's ends go to their nearest input points (their feet). Returns a dict:

    - distance: the largest distance of an edge's end from its foot;
    - split_edges: edges whose ends are nearest to different loops;
    - windings: per loop, how many times the edges walk round it, the way they walk it
      (1 when they walk it once, whichever the way; 0 when no edge lies on it);
    - walked_area: the area the loops enclose as the edges walk them, each edge along its
      loop from its start's foot to its end's: the face's area when the edges walk every
      outer loop counter-clockwise and every hole clockwise, once;
    - chord_area: walked_area less the area of the edges' own polygons, that is, what the
      edges' chords cut off the input's arcs and facets (0 where every input point an edge
      passes is an edge's end)."""
    segment_starts = numpy.concatenate(loops)
    segment_ends = numpy.concatenate([numpy.roll(loop, -1, axis=0) for loop in loops])
    lengths = numpy.linalg.norm(segment_ends - segment_starts, axis=1)
    loop_of = numpy.repeat(numpy.arange(len(loops)), [len(loop) for loop in loops])
    first = numpy.cumsum([0] + [len(loop) for loop in loops])  # each loop's first segment
    loop_lengths = numpy.add.reduceat(lengths, first[:-1])
    # Arclength at each segment's start within its loop, and the shoelace terms summed up to
    # it (cumulative over all segments; a loop's part is a difference).
    arclength = numpy.cumsum(lengths) - lengths - numpy.repeat(numpy.cumsum(loop_lengths) - loop_lengths,
                                                               [len(loop) for loop in loops])
    shoelace = numpy.concatenate([[0.0], numpy.cumsum(_cross2(segment_starts, segment_ends))])
    used = numpy.unique(edges)
    segment, t, feet, distances = nearest_on_segments(nodes[used], segment_starts, segment_ends)
    index = numpy.searchsorted(used, edges)  # k x 2 rows into `used`
    loop = loop_of[segment[index]]
    split = loop[:, 0] != loop[:, 1]
    loop = loop[:, 0]
    length = loop_lengths[loop]
    at = arclength[segment] + t * lengths[segment]
    forward = numpy.mod(at[index[:, 1]] - at[index[:, 0]], length)
    backward = numpy.mod(length - forward, length)
    walked_forward = numpy.bincount(loop, weights=forward, minlength=len(loops))
    walked_backward = numpy.bincount(loop, weights=backward, minlength=len(loops))

    def along(start, end):
        """Twice the signed area term of the path along the loop from foot `start` to foot
        `end` (rows into `used`), the loop's way."""
        i, j = segment[start], segment[end]
        direct = (j > i) | ((j == i) & (t[end] >= t[start]))
        middle = numpy.where(direct, shoelace[j] - shoelace[i + 1],
                             shoelace[first[loop + 1]] - shoelace[i + 1] + shoelace[j] - shoelace[first[loop]])
        return _cross2(feet[start], segment_ends[i]) + middle + _cross2(segment_starts[j], feet[end])

    runs_forward = (walked_forward <= walked_backward)[loop]
    twice = numpy.where(runs_forward, along(index[:, 0], index[:, 1]), -along(index[:, 1], index[:, 0]))
    polygon = _cross2(nodes[edges[:, 0]], nodes[edges[:, 1]])
    return {"distance": float(distances.max(initial=0.0)),
            "split_edges": int(split.sum()),
            "windings": (numpy.minimum(walked_forward, walked_backward) / loop_lengths).tolist(),
            "walked_area": 0.5 * float(twice.sum()),
            "chord_area": 0.5 * float((twice - polygon).sum())}
