# SPDX-License-Identifier: GPL-3.0-or-later
"""Families of random valid faces for the property tests, deterministic per seed: each a
list of loops (lists of (x, y)), the outer loop first. Every face is valid by construction
(simple loops, holes inside the outer loop and apart from it and from each other, no two
points closer than 1e-12 of the face's size), so any error of a stage on one is a failure.

- rectilinear: random_rectilinear's clusters of unit cells, with or without square holes;
- near_rectilinear: the same with every point moved by up to 1.3 % of the shortest edge, so
  that every angle is off by up to 3 degrees;
- star: star-shaped polygons (general angles, sharp reflex vertices), with or without
  circular, rectangular and star-shaped holes;
- arcs: rectilinear clusters whose corners (reflex ones too) are filleted by circular arcs of
  2-10 facets, with round holes of 8-48 facets.

Faces are 2-20 units across, for ElementSize 0.5."""
import math
import random

from random_rectilinear import cell_loops, loops_polydata, random_cells

#: The most an angle of a near-rectilinear face differs from a multiple of 90 degrees.
NEAR_RECTILINEAR_DEGREES = 3.0
#: Holes of star faces keep at least this far from the other loops (0.1 ElementSize).
STAR_HOLE_GAP = 0.05
#: Star faces are test_random_faces' stars (radii up to 100 at ElementSize 5) scaled by this.
STAR_SCALE = 0.1


def star_outline(rng, count, centre, radii):
    """`count` points star-shaped about `centre`: angles sorted, no gap of 0.9 half-turns or
    more between them (so the outline is simple), radii drawn from `radii`."""
    while True:
        angles = sorted(rng.uniform(0.0, 2.0 * math.pi) for _ in range(count))
        gaps = [b - a for a, b in zip(angles, angles[1:])] + [2.0 * math.pi - angles[-1] + angles[0]]
        if max(gaps) < 0.9 * math.pi:
            break
    return [(centre[0] + math.cos(a) * r, centre[1] + math.sin(a) * r)
            for a in angles for r in [rng.uniform(*radii)]]


def random_star_loops(seed, holes=False):
    """A star-shaped polygon of 5-40 vertices, radii 20-100; with holes, radii 60-100 and one
    to four holes near the middle: circles, rectangles or small stars. A hole may reach the
    outer loop (stage 1 refuses such a face)."""
    rng = random.Random(seed)
    loops = [star_outline(rng, rng.randint(5, 40), (0.0, 0.0), (60.0, 100.0) if holes else (20.0, 100.0))]
    centres = []
    for _ in range(rng.randint(1, 4) if holes else 0):
        x, y = rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0)
        if any(math.dist((x, y), c) <= 20.0 for c in centres):
            continue
        centres.append((x, y))
        kind = rng.random()
        if kind < 0.3:
            loops.append([(x + 7.0 * math.cos(k * math.pi / 12.0), y + 7.0 * math.sin(k * math.pi / 12.0))
                          for k in range(24)])
        elif kind < 0.6:
            loops.append([(x - 5.0, y - 4.0), (x + 5.0, y - 4.0), (x + 5.0, y + 4.0), (x - 5.0, y + 4.0)])
        else:
            loops.append(star_outline(rng, rng.randint(4, 12), (x, y), (3.0, 8.0)))
    return loops


def random_star(seed, holes=False):
    """random_star_loops as a vtkPolyData."""
    return loops_polydata(random_star_loops(seed, holes))


def _star(seed, holes):
    """A star face scaled by STAR_SCALE. Star-shaped about the origin, it holds the disc
    out to its edge nearest the origin: a hole is kept only inside that disc, STAR_HOLE_GAP
    from its rim (the holes keep apart by construction: centres 20 apart, radii up to 8)."""
    loops = [_apart([(x * STAR_SCALE, y * STAR_SCALE) for x, y in loop]) for loop in random_star_loops(seed, holes)]
    outer = loops[0]
    inside = min(_distance_to_segment((0.0, 0.0), a, b) for a, b in zip(outer, outer[1:] + outer[:1]))
    kept = [outer]
    for hole in loops[1:]:
        centre = [sum(c) / len(hole) for c in zip(*hole)]
        if math.hypot(*centre) + max(math.dist(centre, p) for p in hole) + STAR_HOLE_GAP <= inside:
            kept.append(hole)
    return kept


def _apart(loop):
    """The loop without the points within 1e-9 of its size of the point kept before them
    (random angles may fall that close; stage 1 refuses points within 1e-12)."""
    reach = 1e-9 * max(math.dist(loop[0], p) for p in loop)
    kept = [loop[0]]
    for p in loop[1:]:
        if math.dist(kept[-1], p) > reach and math.dist(loop[0], p) > reach:
            kept.append(p)
    return kept


def _distance_to_segment(p, a, b):
    ax, ay = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * ax + (p[1] - a[1]) * ay) / (ax * ax + ay * ay)))
    return math.hypot(p[0] - a[0] - t * ax, p[1] - a[1] - t * ay)


def _cells(rng, holes):
    """Unit cells of a cluster: 9 x 9 of 30 cells without holes, 12 x 12 of 90 with two."""
    return random_cells(rng, size=12, cells=90, holes=2) if holes else random_cells(rng, size=9, cells=30)


def _rectilinear(seed, holes):
    return cell_loops(_cells(random.Random(seed), holes))


def _near_rectilinear(seed, holes):
    rng = random.Random(seed)
    loops = cell_loops(_cells(rng, holes))
    # Moving both ends of an edge of length L by up to e turns it by at most atan(2e / L):
    # 1.5 degrees at e = tan(1.5 deg) L / 2, and an angle between two edges by twice that.
    shortest = min(math.dist(a, b) for loop in loops for a, b in zip(loop, loop[1:] + loop[:1]))
    reach = 0.5 * math.tan(math.radians(NEAR_RECTILINEAR_DEGREES / 2.0)) * shortest
    moved = []
    for loop in loops:
        moved.append([])
        for x, y in loop:
            angle, distance = rng.uniform(0.0, 2.0 * math.pi), reach * math.sqrt(rng.random())
            moved[-1].append((x + distance * math.cos(angle), y + distance * math.sin(angle)))
    return moved


def _fillet(loop, rng):
    """The rectilinear loop with each corner, at random, replaced by a circular arc tangent to
    both edges: radius up to 0.45 of the shorter edge (so two fillets of one edge leave some
    of it), 2-10 facets."""
    result = []
    for k, corner in enumerate(loop):
        before, after = loop[k - 1], loop[(k + 1) % len(loop)]
        if rng.random() < 0.3:
            result.append(corner)
            continue
        to_before = [(b - c) / math.dist(before, corner) for b, c in zip(before, corner)]
        to_after = [(a - c) / math.dist(after, corner) for a, c in zip(after, corner)]
        radius = rng.uniform(0.1, 0.45) * min(math.dist(before, corner), math.dist(after, corner))
        centre = [c + radius * (u + v) for c, u, v in zip(corner, to_before, to_after)]
        start = math.atan2(-to_after[1], -to_after[0])  # from the centre to the tangent on `before`'s edge
        end = math.atan2(-to_before[1], -to_before[0])
        sweep = (end - start + math.pi) % (2.0 * math.pi) - math.pi  # a quarter turn, either way
        facets = rng.randint(2, 10)
        result.extend((centre[0] + radius * math.cos(start + sweep * i / facets),
                       centre[1] + radius * math.sin(start + sweep * i / facets)) for i in range(facets + 1))
    return result


def _arcs(seed, holes):
    """Filleted clusters; their hole cells (each with two filled rings around it) become
    circles of radius 0.3-1 around the cell's middle, clockwise."""
    rng = random.Random(seed)
    cells = _cells(rng, holes)
    loops = [_fillet(cell_loops(cells)[0], rng)]
    for x, y in sorted(hole for hole in _hole_cells(cells)):
        radius, facets = rng.uniform(0.3, 1.0), rng.randint(8, 48)
        loops.append([(x + 0.5 + radius * math.cos(-2.0 * math.pi * i / facets),
                       y + 0.5 + radius * math.sin(-2.0 * math.pi * i / facets)) for i in range(facets)])
    return loops


def _hole_cells(cells):
    """The empty cells that the filled ones surround on all eight sides."""
    xs, ys = [x for x, _ in cells], [y for _, y in cells]
    return [(x, y) for x in range(min(xs), max(xs) + 1) for y in range(min(ys), max(ys) + 1)
            if (x, y) not in cells and all((x + i, y + j) in cells for i in (-1, 0, 1) for j in (-1, 0, 1)
                                           if (i, j) != (0, 0))]


#: name -> loops(seed, holes)
FAMILIES = {
    "rectilinear": _rectilinear,
    "near_rectilinear": _near_rectilinear,
    "star": _star,
    "arcs": _arcs,
}
