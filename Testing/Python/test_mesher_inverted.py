# SPDX-License-Identifier: GPL-3.0-or-later
"""A mesh is never silently wrong: the field value InvertedQuadCount is exactly the number of
quads whose scaled Jacobian, against the face's normal (meshcheck's, independent of the
filter), is at most 0, MinScaledJacobian is their smallest, and stage 4 warns, naming the
virtual faces, exactly when the count is not 0 — on every bundled face at faces.json's
element size, on bracket_fillet at ElementSize 0.25 (it folded: 3,417 quads turned over,
which vtkMeshQuality's scaled Jacobian, taking each quad's own normal, reads as positive),
and on Data/Regression/star_sliver_untangled.vtp with the smoother off (its sliver's quads
stay turned over), while Data/Regression/arcs_fold_over_small_hole.vtp,
arcs_fold_over_a_12_gon_hole.vtp, arcs_fold_beside_a_kink_cut.vtp and
arcs_narrow_spike_fan.vtp (filleted faces of the property test, Python.PropertyFaces, that
folded at vertices of 190-230 degrees, cut there now), star_bent_needle.vtp and
star_bent_needle_beside_faces.vtp (stars whose spike's needle is bent at the star's reflex
vertex, cut across it now), star_thin_triangle.vtp
(a star's thin triangle, whose O-grid folded), star_corner_on_straight.vtp (a star's pair
vertex on a straight piece of the boundary, a corner at the mesh's scale),
Data/Regression/arcs_fan_inverted_quad.vtp (a filleted one, whose grid line's anchors fell
out of order), arcs_inverted_quad.vtp (a filleted one, whose flat quad
was pinned by the nodes of a split line), arcs_u_bend.vtp (a slot with filleted corners, one
concave bend that turns by 180 degrees), arcs_turned_over_quad.vtp (a fan at a hole, whose
quads stayed turned over while the untangling was judged by the scaled Jacobian),
star_sliver_untangled.vtp (a star's sliver triangle, the same) and
arcs_bend_cut_across_boundary.vtp (a filleted one, whose bend's cut, snapped to a corner,
crossed the boundary) have none. And
Data/Regression/arcs_small_fillets.vtp, whose fillets are smaller than the element size
(no input point turns by more than the FeatureAngle, but the nodes of their
discretization do), has no flat quad: those nodes are the mesher's corners, as stage 3
counts them (a polygon primitive put a corner on a straight side before). And
bracket_fillet's faceted fillet is split as a bend at ElementSize 0.5, 1 and 4: five maps,
no inverted quad.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import unittest

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.util.numpy_support import vtk_to_numpy

import meshcheck
from agstest import FACES, read, stages
from artgallerysubmap import vtkSubmapTFIMesher


class Warnings:
    def __init__(self, algorithm):
        self.messages = []
        algorithm.AddObserver("WarningEvent", self.record)

    @calldata_type(VTK_STRING)
    def record(self, caller, event, message):
        self.messages.append(message)


def scaled_jacobians(mesh):
    """Every quad's scaled Jacobian against the normal of the (planar, xy) face."""
    points = vtk_to_numpy(mesh.GetPoints().GetData())
    quads = vtk_to_numpy(mesh.GetPolys().GetConnectivityArray()).reshape(-1, 4)
    return meshcheck.min_scaled_jacobians(points, quads)


class InvertedQuads(unittest.TestCase):
    def check(self, name, element_size, smoothing_iterations=None):
        mesher = vtkSubmapTFIMesher()
        mesher.SetNumberOfThreads(2)
        if smoothing_iterations is not None:
            mesher.SetSmoothingIterations(smoothing_iterations)
        mesher.SetInputData(stages(read(name), element_size)[2])
        warnings = Warnings(mesher)
        mesher.Update()
        mesh = mesher.GetOutput()
        self.assertGreater(mesh.GetNumberOfCells(), 0, name)
        jacobians = scaled_jacobians(mesh)
        counted = int((jacobians <= 0.0).sum())
        fields = mesh.GetFieldData()
        self.assertEqual(fields.GetArray("InvertedQuadCount").GetValue(0), counted, name)
        self.assertAlmostEqual(fields.GetArray("MinScaledJacobian").GetValue(0), jacobians.min(), delta=1e-9)
        inverted_warnings = [m for m in warnings.messages if "flat or inverted" in m]
        self.assertEqual(len(inverted_warnings), 1 if counted else 0, (name, warnings.messages))
        return counted, inverted_warnings

    def assert_untangled(self, *names):
        for name in names:
            with self.subTest(face=name):
                counted, _ = self.check(name, 0.5)
                self.assertEqual(counted, 0)

    def test_bundled_faces(self):
        for face in FACES:
            with self.subTest(face=face["name"]):
                self.check(face["name"], face["element_size"])

    def test_grid_lines_anchored_out_of_order_do_not_fan(self):
        # A filleted face with holes of the property test: a grid line through its chain of
        # maps ends at vertices far below a split line, whose projections onto it fell out
        # of order; the first one taken squeezed 13 of its 17 nodes into 0.1 of its 8.2, and
        # the quads between it and a hole's arc folded. The most anchors that hold together
        # are kept.
        counted, _ = self.check("Regression/arcs_fan_inverted_quad", 0.5)
        self.assertEqual(counted, 0)

    def test_a_u_shaped_bend_gets_a_vertex_on_each_fillet(self):
        # A filleted face of the property test (arcs:0:1:56488 of seed 1's 10^5): a slot
        # 0.88 wide whose bottom corners are rounded by 0.2 is one concave bend at
        # ElementSize 0.5, turning by 180 degrees. Stage 1 gave it one virtual reflex
        # vertex, in the middle of the slot's bottom; the fillets stayed in a map's side as
        # vertices of 215 and 235 degrees, and its corner quad was flat.
        marker = stages(read("Regression/arcs_u_bend"), 0.5)[0]
        kinds = marker.GetPointData().GetArray("VertexKind")
        in_slot = [i for i in range(marker.GetNumberOfPoints()) if kinds.GetValue(i) == 3
                   and 3.5 < marker.GetPoint(i)[0] < 4.4 and 866.6 < marker.GetPoint(i)[1] < 866.85]
        self.assertEqual(len(in_slot), 2)
        counted, _ = self.check("Regression/arcs_u_bend", 0.5)
        self.assertEqual(counted, 0)

    def test_a_bend_cut_that_would_cross_the_boundary_is_not_made(self):
        # A filleted face with holes of the property test (arcs:1:1:15009 of seed 1's 10^5):
        # the ray from a concave fillet's middle ran just below a straight piece of the
        # boundary and met the next side 0.01 below its corner; snapped to the corner, the
        # split line crossed the boundary, and the part above it, a polygon crossing itself,
        # had a quad turned over. Such a cut is not made (the ray down from the fillet is).
        counted, _ = self.check("Regression/arcs_bend_cut_across_boundary", 0.5)
        self.assertEqual(counted, 0)

    def test_untangling_not_judged_by_the_scaled_jacobian_alone(self):
        # Judged by their cells' smallest scaled Jacobian, the untangling steps left these
        # quads turned over (a fan at a hole; a star's sliver triangle, 3 quads): an
        # unjudged try from the same start mends them.
        self.assert_untangled("Regression/arcs_turned_over_quad", "Regression/star_sliver_untangled")

    def test_a_faceted_fillet_is_split_at_fine_sizes(self):
        # Its nodes on one facet run straight: the bend goes on through them (it stopped
        # there, and the map of the chamfered part folded: 194 inverted quads at 1). At
        # 0.25, where a facet holds more nodes than a bend runs through, the corners' side
        # lengths keep the chamfered part's map from folding (3,417 quads turned over).
        for element_size in (0.5, 1.0, 4.0):
            with self.subTest(element_size=element_size):
                mesher = vtkSubmapTFIMesher()
                mesher.SetInputData(stages(read("bracket_fillet"), element_size)[2])
                mesher.Update()
                fields = mesher.GetOutput().GetFieldData()
                self.assertEqual(fields.GetArray("InvertedQuadCount").GetValue(0), 0)
                self.assertEqual(fields.GetArray("MapFaceCount").GetValue(0), 5)
                self.assertGreater(fields.GetArray("MinScaledJacobian").GetValue(0), 0.6)

    def test_bracket_fillet_at_a_quarter_does_not_fold(self):
        counted, _ = self.check("bracket_fillet", 0.25)
        self.assertEqual(counted, 0)

    def test_fillets_below_the_element_size_are_corners(self):
        counted, _ = self.check("Regression/arcs_small_fillets", 0.5)
        self.assertEqual(counted, 0)

    def test_a_quad_pinned_by_a_split_line_is_untangled(self):
        # Its face's own smoothing moves only the face's interior nodes; the flat quad's
        # nodes on a split line move in the second pass.
        counted, _ = self.check("Regression/arcs_inverted_quad", 0.5)
        self.assertEqual(counted, 0)

    def test_a_face_too_thin_for_its_cells_is_meshed_finer(self):
        # A filleted face of the property test (arcs:0:1:23152 of seed 1's 10^5) whose map
        # below a round lobe was one cell across, every node on the boundary: one quad stayed
        # turned over. Its virtual faces' sizes are halved and the mesh made again.
        counted, _ = self.check("Regression/arcs_thin_map_refined", 0.5)
        self.assertEqual(counted, 0)

    def test_a_strip_its_chain_of_maps_holds_to_one_cell_is_meshed_finer(self):
        # arcs:1:0:8105 of the property test's 10,000: a strip below a fillet's split, 5 sizes
        # long, was one cell across at any size, since the cheapest counts of its chain of
        # maps (whose sides hold short fillet edges) kept its long edges at one cell. Meshed
        # again, a tangled face's edges get at least half their targets.
        self.assert_untangled("Regression/arcs_strip_held_by_its_chain")

    def test_a_needle_bent_at_a_reflex_vertex_is_cut_across_it(self):
        # Stars of the property test (star:0:0:3150 and star:1:0:3567 of CI's 10,000): a
        # spike's needle between two split lines, bent at the star's reflex vertex (184
        # degrees, 0.17 and 0.25 across at ElementSize 0.5). No node across the bend lay both
        # in the vertex's wedge and beyond the cells of the other side: 3 and 1 quads folded.
        # The second cut ends on a split line, giving the face beside a vertex.
        self.assert_untangled("Regression/star_bent_needle", "Regression/star_bent_needle_beside_faces")

    def test_a_thin_triangle_is_no_round_face(self):
        # A star of the property test (star:1:0:3767 of CI's 10,000): a triangle of 5, 11 and
        # 154 degrees between split lines has fewer than three corners below 150 degrees, and
        # became an O-grid, whose maps at the tips folded (3 quads). Tangled so, the face is
        # meshed again with its round faces that have a corner below 45 degrees as primitives.
        counted, _ = self.check("Regression/star_thin_triangle", 0.5)
        self.assertEqual(counted, 0)

    def test_a_vertex_the_boundary_runs_straight_through_is_no_corner(self):
        # A star of the property test (star:0:1:56702 of seed 1's 10^5): a pair vertex on a
        # straight piece of the boundary, 0.2 before an input point turning by 15 degrees
        # (below the FeatureAngle), was a corner of 165 degrees at the mesh's scale; the first
        # node along its edge lay on the straight piece, and the quad at the corner was flat.
        self.assert_untangled("Regression/star_corner_on_straight")

    def test_a_face_folding_at_a_vertex_of_190_to_230_degrees_is_cut_there(self):
        # The last faces of the property test's 10^5 run (seed 1) with quads folded, all
        # filleted with holes: virtual faces wrapping a 12-gon hole smaller than the element
        # size, whose corners lie on the reflex rule's 210 degrees (arcs:1:1:42409 and 577:
        # 37 and 34 quads folded into the hole), one beside a kink's cut (56561: 1) and a
        # narrow spike meshed as a fan of one primitive (98665: 2). No split takes vertices
        # of 190-230 degrees; where a face folds, each is cut in turn, and the mesh that
        # does not fold is kept (docs/MESHER.md, section 1).
        self.assert_untangled("Regression/arcs_fold_over_small_hole", "Regression/arcs_fold_over_a_12_gon_hole",
                              "Regression/arcs_fold_beside_a_kink_cut", "Regression/arcs_narrow_spike_fan")

    def test_a_face_the_smoother_does_not_untangle(self):
        # With the smoother off, star_sliver_untangled's sliver triangle keeps quads turned
        # over: the count and the warning name them (no face of the property test's runs
        # folds with it on now).
        counted, warnings = self.check("Regression/star_sliver_untangled", 0.5, smoothing_iterations=0)
        self.assertGreater(counted, 0,
                           "star_sliver_untangled meshes cleanly unsmoothed now: pick another case for the warning")
        self.assertIn("%d quad%s of the mesh %s flat or inverted" % (counted, "" if counted == 1 else "s",
                                                                    "is" if counted == 1 else "are"), warnings[0])
        self.assertIn("in virtual face", warnings[0])


if __name__ == "__main__":
    unittest.main()
