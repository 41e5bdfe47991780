# SPDX-License-Identifier: GPL-3.0-or-later
"""The export example (examples/export_mesh.py) on two faces in one input: every file it
writes reads back with the mesh's node and cell counts and quads only, through ParaView's
readers (.vtu, .exo: one element block per face), meshio (.msh, .inp) and Gmsh's own API
(.msh)."""
import os
import sys
import tempfile
import unittest

import gmsh
import meshio
from vtkmodules.vtkCommonDataModel import VTK_QUAD
from vtkmodules.vtkCommonTransforms import vtkTransform
from vtkmodules.vtkFiltersCore import vtkAppendPolyData
from vtkmodules.vtkIOExodus import vtkExodusIIReader
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter, vtkXMLUnstructuredGridReader

from agstest import read, transformed

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples"))
import export_mesh  # noqa: E402

#: Gmsh's element type of the 4-node quadrangle.
GMSH_QUAD = 3


def two_faces():
    """plate_two_slots and, beside it, l_shape: one input, two faces."""
    shift = vtkTransform()
    shift.Translate(200.0, 0.0, 0.0)
    append = vtkAppendPolyData()
    append.AddInputData(read("plate_two_slots"))
    append.AddInputData(transformed(read("l_shape"), shift))
    append.Update()
    return append.GetOutput()


class Exports(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.folder = tempfile.TemporaryDirectory()
        face_file = os.path.join(cls.folder.name, "two_faces.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(two_faces())
        writer.SetFileName(face_file)
        writer.Write()
        cls.mesh = export_mesh.mesh_face(face_file, 5.0, os.environ["AGS_PLUGIN"])
        cls.paths = export_mesh.export(cls.mesh, cls.folder.name, "two_faces")
        cls.nodes = cls.mesh.GetNumberOfPoints()
        cls.quads = cls.mesh.GetNumberOfCells()

    @classmethod
    def tearDownClass(cls):
        cls.folder.cleanup()

    def test_the_mesh_has_two_faces(self):
        face_ids = self.mesh.GetCellData().GetArray("FaceId")
        self.assertEqual(face_ids.GetRange(), (0.0, 1.0))
        self.assertGreater(self.quads, 100)

    def test_vtu_reads_back(self):
        reader = vtkXMLUnstructuredGridReader()
        reader.SetFileName(self.paths["vtu"])
        reader.Update()
        grid = reader.GetOutput()
        self.assertEqual((grid.GetNumberOfPoints(), grid.GetNumberOfCells()), (self.nodes, self.quads))
        self.assertTrue(all(grid.GetCellType(c) == VTK_QUAD for c in range(grid.GetNumberOfCells())))

    def test_exodus_reads_back_with_a_block_per_face(self):
        reader = vtkExodusIIReader()
        reader.SetFileName(self.paths["exo"])
        reader.UpdateInformation()
        self.assertEqual(reader.GetNumberOfObjects(vtkExodusIIReader.ELEM_BLOCK), 2)
        reader.Update()
        blocks = reader.GetOutput().GetBlock(0)
        points = cells = 0
        for b in range(blocks.GetNumberOfBlocks()):
            grid = blocks.GetBlock(b)
            cells += grid.GetNumberOfCells()
            self.assertTrue(all(grid.GetCellType(c) == VTK_QUAD for c in range(grid.GetNumberOfCells())))
            points += grid.GetNumberOfPoints()  # a block's own nodes: the faces share none
        self.assertEqual((points, cells), (self.nodes, self.quads))

    def test_msh_and_inp_read_back_through_meshio(self):
        for fmt in ("msh", "inp"):
            read_back = meshio.read(self.paths[fmt])
            self.assertEqual(len(read_back.points), self.nodes, fmt)
            self.assertEqual([block.type for block in read_back.cells], ["quad"], fmt)
            self.assertEqual(len(read_back.cells[0].data), self.quads, fmt)
        face_sets = meshio.read(self.paths["inp"]).cell_sets
        self.assertEqual(sorted(face_sets), ["face_0", "face_1"])
        self.assertEqual(sum(len(s[0]) for s in face_sets.values()), self.quads)

    def test_msh_reads_back_through_gmsh(self):
        gmsh.initialize(readConfigFiles=False)
        try:
            gmsh.option.setNumber("General.Terminal", 0)
            gmsh.open(self.paths["msh"])
            self.assertEqual(gmsh.option.getNumber("Mesh.MshFileVersion"), 4.1)
            node_tags, _, _ = gmsh.model.mesh.getNodes()
            types, tags, _ = gmsh.model.mesh.getElements(2)
            self.assertEqual(len(node_tags), self.nodes)
            self.assertEqual([int(t) for t in types], [GMSH_QUAD])
            self.assertEqual(len(tags[0]), self.quads)
        finally:
            gmsh.finalize()


if __name__ == "__main__":
    unittest.main()
