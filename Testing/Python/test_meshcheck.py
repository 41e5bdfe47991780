# SPDX-License-Identifier: GPL-3.0-or-later
"""meshcheck itself, on hand-built meshes whose answers are known: a 3 x 2 grid of unit
squares (also turned into a tilted plane, and with every cell reversed), the same with a
hanging node, with duplicate points, folded quads, a node of valence 3 inside, and
triangles.

Run with pvpython; needs nothing but vtkmodules."""
import math
import sys
import unittest

import numpy

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter

import meshcheck

SQRT_HALF = math.sqrt(0.5)


def mesh_of(coordinates, polygons, lines=()):
    """A vtkPolyData of the points ((x, y) or (x, y, z)), polygons and lines (point ids)."""
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for c in coordinates:
        points.InsertNextPoint(c[0], c[1], c[2] if len(c) > 2 else 0.0)
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    for attribute, chains in (("SetPolys", polygons), ("SetLines", lines)):
        array = vtkCellArray()
        for chain in chains:
            array.InsertNextCell(len(chain), chain)
        getattr(mesh, attribute)(array)
    return mesh


def grid_points(columns, rows):
    """The (columns + 1) x (rows + 1) corners of unit squares, row by row."""
    return [(i, j) for j in range(rows + 1) for i in range(columns + 1)]


def grid_cells(columns, rows):
    """Counter-clockwise unit squares over grid_points, row by row."""
    def point(i, j):
        return j * (columns + 1) + i
    return [[point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)]
            for j in range(rows) for i in range(columns)]


def grid(columns=3, rows=2):
    return mesh_of(grid_points(columns, rows), grid_cells(columns, rows))


def rectangle_outline(width, height):
    """The closed polyline round [0, width] x [0, height], as an input face gives it."""
    return mesh_of([(0, 0), (width, 0), (width, height), (0, height)], [], lines=[[0, 1, 2, 3, 0]])


def tilted(mesh):
    """The mesh turned about a skew axis and moved far from the origin."""
    transform = vtkTransform()
    transform.Translate(1000.0, -250.0, 75.0)
    transform.RotateWXYZ(37.0, 1.0, 2.0, 0.5)
    flt = vtkTransformPolyDataFilter()
    flt.SetInputData(mesh)
    flt.SetTransform(transform)
    flt.SetOutputPointsPrecision(1)  # double
    flt.Update()
    return flt.GetOutput()


class StructuredGrid(unittest.TestCase):
    """A 3 x 2 grid of unit squares: every answer is the ideal one."""

    def check_ideal(self, mesh):
        joints = meshcheck.conformity(mesh)
        self.assertEqual(len(joints["interior_edges"]), 7)  # 3 along y = 1, 2 on each of x = 1, 2
        self.assertEqual(len(joints["boundary_edges"]), 10)
        self.assertEqual(joints["overused_edges"], [])
        self.assertEqual(joints["misoriented_edges"], [])
        self.assertEqual(joints["hanging_nodes"], [])
        self.assertEqual(joints["duplicate_points"], [])
        self.assertTrue(joints["conforming"])
        corners = meshcheck.angles(mesh)
        self.assertEqual(len(corners["per_quad"]), 6)
        for _, quad in corners["per_quad"]:
            for angle in quad:
                self.assertAlmostEqual(angle, 90.0, places=9)
        self.assertAlmostEqual(corners["max_deviation"], 0.0, places=9)
        self.assertEqual(corners["percent_within_5"], 100.0)
        jacobians = meshcheck.scaled_jacobian(mesh)
        for value in jacobians["vtk"] + jacobians["face_normal"]:
            self.assertAlmostEqual(value, 1.0, places=9)
        irregular = meshcheck.irregular_interior_nodes(mesh)
        self.assertEqual((irregular["count"], irregular["interior"], irregular["percent"]), (0, 2, 0.0))
        self.assertAlmostEqual(meshcheck.area(mesh), 6.0, places=9)
        loops = meshcheck.boundary_loops(mesh)
        self.assertEqual(len(loops["loops"]), 1)
        self.assertEqual(len(loops["loops"][0]), 10)
        self.assertAlmostEqual(loops["signed_areas"][0], 6.0, places=9)
        self.assertEqual(loops["open_chains"], [])

    def test_grid(self):
        mesh = grid()
        self.check_ideal(mesh)
        self.assertEqual(meshcheck.face_normal(mesh), (0.0, 0.0, 1.0))
        summary = meshcheck.summary(mesh, face=rectangle_outline(3, 2))
        self.assertEqual((summary["quads"], summary["triangles"], summary["other_cells"]), (6, 0, 0))
        self.assertEqual(summary["points"], 12)
        self.assertEqual(summary["percent_quads_within_5_degrees"], 100.0)
        self.assertAlmostEqual(summary["min_scaled_jacobian"], 1.0, places=9)
        self.assertEqual(summary["cells_with_negative_jacobian"], 0)
        self.assertEqual(summary["percent_irregular_interior_nodes"], 0.0)
        self.assertTrue(summary["conforming"])
        self.assertEqual(summary["boundary_loops"], 1)
        self.assertAlmostEqual(summary["max_boundary_distance"], 0.0, places=12)

    def test_tilted_plane(self):
        """Far from the origin, in a plane through no axis: the same answers."""
        self.check_ideal(tilted(grid()))

    def test_reversed_cells(self):
        """Every cell clockwise around +z: the face normal turns with them."""
        mesh = mesh_of(grid_points(3, 2), [list(reversed(c)) for c in grid_cells(3, 2)])
        self.check_ideal(mesh)
        self.assertEqual(meshcheck.face_normal(mesh), (0.0, 0.0, -1.0))

    def test_distance_to_polyline(self):
        outline = rectangle_outline(3, 2)
        distances = meshcheck.distance_to_polyline([(1.5, 2.5, 0), (1.5, 1.0, 0), (4, 3, 0), (2, 0, 0)], outline)
        for got, expected in zip(distances, [0.5, 1.0, math.sqrt(2.0), 0.0]):
            self.assertAlmostEqual(got, expected, places=12)
        points = grid().GetPoints()  # a vtkPoints works too: the inner points are 1 inside
        self.assertEqual(sorted(round(d, 12) for d in meshcheck.distance_to_polyline(points, outline)),
                         [0.0] * 10 + [1.0] * 2)
        polygon = mesh_of([(0, 0), (3, 0), (3, 2), (0, 2)], [[0, 1, 2, 3]])  # closes by itself
        self.assertAlmostEqual(meshcheck.distance_to_polyline([(0.0, 1.0, 0)], polygon)[0], 0.0)


class NonConforming(unittest.TestCase):
    def test_hanging_node(self):
        """The bottom-left square split in two across: (1, 0.5) lies inside the edge
        (1, 0)-(1, 1) of the square on its right, which is not split."""
        coordinates = grid_points(3, 2) + [(0, 0.5), (1, 0.5)]
        left, middle = 12, 13
        polygons = grid_cells(3, 2)[1:] + [[0, 1, middle, left], [left, middle, 5, 4]]
        mesh = mesh_of(coordinates, polygons)
        joints = meshcheck.conformity(mesh)
        self.assertEqual(joints["hanging_nodes"], [middle])
        self.assertEqual(joints["hanging"], [(middle, (1, 5))])
        self.assertFalse(joints["conforming"])
        # the long edge and the two short ones are used once each, like the boundary
        self.assertEqual(len(joints["boundary_edges"]), 11 + 3)
        self.assertEqual(joints["duplicate_points"], [])
        # they make a second loop, of no area, through the hanging node
        loops = meshcheck.boundary_loops(mesh)
        self.assertEqual(len(loops["loops"]), 2)
        self.assertEqual(sorted(len(loop) for loop in loops["loops"]), [3, 11])
        self.assertEqual(sorted(round(a, 12) for a in loops["signed_areas"]), [0.0, 6.0])
        self.assertAlmostEqual(meshcheck.area(mesh), 6.0, places=12)
        summary = meshcheck.summary(mesh)
        self.assertEqual(summary["hanging_nodes"], 1)
        self.assertFalse(summary["conforming"])
        self.assertEqual(summary["percent_quads_within_5_degrees"], 100.0)

    def test_hanging_node_in_a_tilted_plane(self):
        coordinates = grid_points(3, 2) + [(0, 0.5), (1, 0.5)]
        polygons = grid_cells(3, 2)[1:] + [[0, 1, 13, 12], [12, 13, 5, 4]]
        self.assertEqual(meshcheck.conformity(tilted(mesh_of(coordinates, polygons)))["hanging_nodes"], [13])

    def test_duplicate_points(self):
        """Two squares side by side with their own copies of the shared edge's points: by
        ids they do not meet, and only the duplicate points tell."""
        mesh = mesh_of([(0, 0), (1, 0), (1, 1), (0, 1), (1, 0), (2, 0), (2, 1), (1, 1)],
                       [[0, 1, 2, 3], [4, 5, 6, 7]])
        joints = meshcheck.conformity(mesh)
        self.assertEqual(joints["duplicate_points"], [(1, 4), (2, 7)])
        self.assertEqual(joints["hanging_nodes"], [])
        self.assertEqual(joints["interior_edges"], [])
        self.assertFalse(joints["conforming"])
        self.assertEqual(len(meshcheck.boundary_loops(mesh)["loops"]), 2)

    def test_points_apart_by_more_than_the_tolerance(self):
        mesh = mesh_of([(0, 0), (1, 0), (1, 1), (0, 1), (1 + 1e-3, 0), (2, 0), (2, 1), (1 + 1e-3, 1)],
                       [[0, 1, 2, 3], [4, 5, 6, 7]])
        self.assertEqual(meshcheck.conformity(mesh)["duplicate_points"], [])

    def test_edge_used_three_times(self):
        mesh = mesh_of([(0, 0), (1, 0), (1, 1), (0, 1), (1, -1), (0, -1), (0.5, 2)],
                       [[0, 1, 2, 3], [0, 5, 4, 1], [1, 0, 6]])
        joints = meshcheck.conformity(mesh)
        self.assertEqual(joints["overused_edges"], [(0, 1)])
        self.assertFalse(joints["conforming"])


class Folded(unittest.TestCase):
    def test_dart(self):
        """A concave quad: its reflex corner has a negative Jacobian."""
        mesh = mesh_of([(0, 0), (2, 0), (0.5, 0.5), (0, 2)], [[0, 1, 2, 3]])
        jacobians = meshcheck.scaled_jacobian(mesh)
        # at (0.5, 0.5): to (0, 2) is (-0.5, 1.5), to (2, 0) is (1.5, -0.5)
        expected = (-0.5 * -0.5 - 1.5 * 1.5) / (0.25 + 2.25)
        self.assertAlmostEqual(jacobians["min_face_normal"], expected, places=12)
        self.assertAlmostEqual(jacobians["min_vtk"], expected, places=12)
        corners = meshcheck.angles(mesh)["per_quad"][0][1]
        self.assertGreater(corners[2], 180.0)
        self.assertAlmostEqual(sum(corners), 360.0, places=9)

    def test_node_dragged_across_an_edge(self):
        """The grid with its inner node (1, 1) moved to (2.6, 1.5), past the node (2, 1):
        the cells round it fold, and both measures go negative. The top middle cell crosses
        itself, and the two disagree on it: Verdict measures it against its own axes'
        normal, which is turned over, the recomputation against the face normal."""
        coordinates = grid_points(3, 2)
        coordinates[5] = (2.6, 1.5)
        mesh = mesh_of(coordinates, grid_cells(3, 2))
        jacobians = meshcheck.scaled_jacobian(mesh)
        self.assertLess(jacobians["face_normal"][1], -0.7)  # at (2, 1)
        self.assertLess(jacobians["face_normal"][4], -0.8)
        self.assertAlmostEqual(jacobians["vtk"][4], -1.0, places=12)
        for cell, (ours, verdict) in enumerate(zip(jacobians["face_normal"], jacobians["vtk"])):
            if cell != 4:
                self.assertAlmostEqual(ours, verdict, places=12)
        summary = meshcheck.summary(mesh)
        self.assertLess(summary["min_scaled_jacobian"], 0.0)
        self.assertEqual(summary["cells_with_negative_jacobian"], 2)
        self.assertTrue(meshcheck.conformity(mesh)["conforming"])  # folded, but conforming

    def test_node_dragged_onto_an_edge_line(self):
        """Moved to (2.5, 1.5) instead, the edge from (1, 0) runs through the node (2, 1):
        a node inside another cell's edge, so not conforming."""
        coordinates = grid_points(3, 2)
        coordinates[5] = (2.5, 1.5)
        joints = meshcheck.conformity(mesh_of(coordinates, grid_cells(3, 2)))
        self.assertEqual(joints["hanging"], [(6, (1, 5))])
        self.assertFalse(joints["conforming"])

    def test_one_cell_turned_over(self):
        """One cell of the grid reversed: -1 against the face normal, while Verdict, which
        measures each quad against its own normal, still says 1."""
        polygons = grid_cells(3, 2)
        polygons[4] = list(reversed(polygons[4]))  # the top middle one
        mesh = mesh_of(grid_points(3, 2), polygons)
        jacobians = meshcheck.scaled_jacobian(mesh)
        self.assertAlmostEqual(jacobians["face_normal"][4], -1.0, places=12)
        self.assertAlmostEqual(jacobians["vtk"][4], 1.0, places=12)
        self.assertEqual(len(meshcheck.conformity(mesh)["misoriented_edges"]), 3)
        self.assertEqual([round(a, 9) for a in meshcheck.angles(mesh)["per_quad"][4][1]], [270.0] * 4)
        self.assertEqual(meshcheck.angles(mesh)["percent_within_5"], 100.0 * 5 / 6)


class Valence(unittest.TestCase):
    def test_valence_three(self):
        """A triangle cut into three quads that meet at its centroid, of valence 3."""
        coordinates = [(0, 0), (6, 0), (0, 6), (3, 0), (3, 3), (0, 3), (2, 2)]
        centre = 6
        mesh = mesh_of(coordinates, [[0, 3, centre, 5], [1, 4, centre, 3], [2, 5, centre, 4]])
        irregular = meshcheck.irregular_interior_nodes(mesh)
        self.assertEqual((irregular["nodes"], irregular["interior"], irregular["percent"]), ([centre], 1, 100.0))
        self.assertTrue(meshcheck.conformity(mesh)["conforming"])
        self.assertAlmostEqual(meshcheck.area(mesh), 18.0, places=12)
        self.assertLess(meshcheck.angles(mesh)["percent_within_5"], 100.0)

    def test_valence_four_and_five(self):
        """The 3 x 2 grid's inner nodes have valence 4; cutting the bottom middle square
        into two triangles along its diagonal from (1, 0) to (2, 1) gives the inner node
        (2, 1) valence 5 and leaves (1, 1) at 4."""
        polygons = grid_cells(3, 2)
        a, b, c, d = polygons[1]  # the bottom middle square, round the nodes 1, 2, 6, 5
        mesh = mesh_of(grid_points(3, 2), polygons[:1] + polygons[2:] + [[a, b, c], [a, c, d]])
        irregular = meshcheck.irregular_interior_nodes(mesh)
        self.assertEqual(irregular["nodes"], [6])
        self.assertEqual(irregular["percent"], 50.0)


class Triangles(unittest.TestCase):
    def test_right_triangle(self):
        mesh = mesh_of([(0, 0), (1, 0), (0, 1)], [[0, 1, 2]])
        jacobians = meshcheck.scaled_jacobian(mesh)
        expected = SQRT_HALF * 2.0 / math.sqrt(3.0)  # sin 45 at the acute corners, scaled
        self.assertAlmostEqual(jacobians["min_face_normal"], expected, places=12)
        self.assertAlmostEqual(jacobians["min_vtk"], expected, places=12)
        summary = meshcheck.summary(mesh)
        self.assertEqual((summary["quads"], summary["triangles"]), (0, 1))
        self.assertIsNone(summary["percent_quads_within_5_degrees"])
        self.assertIsNone(summary["percent_irregular_interior_nodes"])
        self.assertTrue(summary["conforming"])
        self.assertAlmostEqual(summary["area"], 0.5, places=12)
        self.assertEqual(meshcheck.boundary_loops(mesh)["loops"], [[0, 1, 2]])

    def test_equilateral_triangle(self):
        mesh = mesh_of([(0, 0), (1, 0), (0.5, math.sqrt(0.75))], [[0, 1, 2]])
        jacobians = meshcheck.scaled_jacobian(mesh)
        self.assertAlmostEqual(jacobians["min_face_normal"], 1.0, places=12)
        self.assertAlmostEqual(jacobians["min_vtk"], 1.0, places=12)

    def test_lines_in_the_mesh_are_ignored(self):
        """A polydata with a line before its polygons: the per-cell values still line up."""
        mesh = mesh_of([(0, 0), (1, 0), (0, 1), (1, 1)], [[0, 1, 2], [1, 3, 2]], lines=[[0, 3]])
        jacobians = meshcheck.scaled_jacobian(mesh)
        self.assertEqual(len(jacobians["vtk"]), 2)
        for ours, verdict in zip(jacobians["face_normal"], jacobians["vtk"]):
            self.assertAlmostEqual(ours, verdict, places=12)


class WholeMeshChecks(unittest.TestCase):
    """The numpy checks for meshes of many faces, on the grid and its broken variants."""

    OUTLINE = [numpy.array([(0.0, 0.0), (3.0, 0.0), (3.0, 2.0), (0.0, 2.0)])]

    def walk(self, coordinates, polygons, loops=None):
        mesh = mesh_of(coordinates, polygons)
        points = meshcheck.point_array(mesh)
        edges = meshcheck.quad_edges(meshcheck.quad_array(mesh))
        return edges, meshcheck.boundary_walk(points[:, :2], edges["boundary"], loops or self.OUTLINE)

    def test_grid(self):
        mesh = grid()
        points, quads = meshcheck.point_array(mesh), meshcheck.quad_array(mesh)
        self.assertTrue(numpy.allclose(meshcheck.min_scaled_jacobians(points, quads), 1.0))
        self.assertTrue(numpy.allclose(meshcheck.signed_areas(points, quads), 1.0))
        edges, walk = self.walk(grid_points(3, 2), grid_cells(3, 2))
        self.assertEqual((len(edges["boundary"]), edges["overused"], edges["misoriented"]), (10, 0, 0))
        self.assertEqual((walk["distance"], walk["split_edges"], walk["windings"]), (0.0, 0, [1.0]))
        self.assertAlmostEqual(walk["walked_area"], 6.0, places=12)
        self.assertAlmostEqual(walk["chord_area"], 0.0, places=12)

    def test_the_outline_given_clockwise(self):
        _, walk = self.walk(grid_points(3, 2), grid_cells(3, 2), [self.OUTLINE[0][::-1]])
        self.assertEqual(walk["windings"], [1.0])
        self.assertAlmostEqual(walk["walked_area"], 6.0, places=12)

    def test_hanging_node(self):
        coordinates = grid_points(3, 2) + [(0, 0.5), (1, 0.5)]
        edges, walk = self.walk(coordinates, grid_cells(3, 2)[1:] + [[0, 1, 13, 12], [12, 13, 5, 4]])
        self.assertEqual(len(edges["boundary"]), 11 + 3)
        # Node 5, (1, 1), ends edges of one quad but is 1 inside; their feet go back and
        # forth, not round the loop.
        self.assertAlmostEqual(walk["distance"], 1.0)

    def test_duplicate_points(self):
        coordinates = [(0, 0), (1, 0), (1, 1), (0, 1), (1, 0), (2, 0), (2, 1), (1, 1)]
        outline = [numpy.array([(0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (0.0, 1.0)])]
        _, walk = self.walk(coordinates, [[0, 1, 2, 3], [4, 5, 6, 7]], outline)
        self.assertEqual(walk["distance"], 0.0)
        self.assertAlmostEqual(walk["windings"][0], 2.0)  # on to (1, 1), back down to (1, 0)

    def test_a_missing_cell(self):
        _, walk = self.walk(grid_points(3, 2), grid_cells(3, 2)[:-1])
        self.assertGreater(walk["distance"], 0.9)

    def test_turned_over_and_overused(self):
        cells = grid_cells(3, 2)
        edges, _ = self.walk(grid_points(3, 2), cells[:-1] + [list(reversed(cells[-1]))])
        self.assertEqual(edges["misoriented"], 2)
        points = meshcheck.point_array(mesh_of(grid_points(3, 2), [list(reversed(cells[-1]))]))
        self.assertLess(meshcheck.min_scaled_jacobians(points, numpy.array([list(reversed(cells[-1]))]))[0], 0.0)
        # A corner cell twice: its two inner edges in three quads, its two outer ones walked
        # twice the same way.
        edges = meshcheck.quad_edges(numpy.array(cells + [cells[0]]))
        self.assertEqual((edges["overused"], edges["misoriented"]), (2, 2))
        self.assertEqual(meshcheck.quad_edges(numpy.array(cells + [cells[0], cells[0]]))["overused"], 4)

    def test_ids_past_32_bits_squared(self):
        """Edge keys multiply two ids: 32-bit ids (as VTK may store them) must not wrap."""
        quads = (numpy.array(grid_cells(3, 2)) + 100000).astype(numpy.int32)
        edges = meshcheck.quad_edges(quads)
        self.assertEqual((len(edges["boundary"]), edges["overused"], edges["misoriented"]), (10, 0, 0))

    def test_chords_across_an_arc(self):
        """A half disk of 16 facets meshed as one quad through four of its points: the walk
        follows the facets, the chords cut off the rest."""
        arc = [(math.cos(math.pi * k / 16), math.sin(math.pi * k / 16)) for k in range(17)]
        loop = numpy.array(arc)
        coordinates = [arc[0], arc[5], arc[11], arc[16]]
        _, walk = self.walk(coordinates, [[0, 1, 2, 3]], [loop])
        self.assertLess(walk["distance"], 1e-12)
        self.assertAlmostEqual(walk["windings"][0], 1.0, places=12)
        polygon_area = 0.5 * abs(sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(arc, arc[1:] + arc[:1])))
        self.assertAlmostEqual(walk["walked_area"], polygon_area, places=12)
        quad_area = 0.5 * sum(a[0] * b[1] - b[0] * a[1] for a, b in zip(coordinates, coordinates[1:] + coordinates[:1]))
        self.assertAlmostEqual(walk["chord_area"], polygon_area - quad_area, places=12)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
