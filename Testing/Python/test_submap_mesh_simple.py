# SPDX-License-Identifier: GPL-3.0-or-later
""""Submap Mesh" in paraview.simple: the plugin defines SubmapMesh() in the Art Gallery
Submap menu category, with the one-step filter's parameters and two output ports (Mesh,
Partition) that hold what vtkSubmapMesh gives.

Environment: AGS_PLUGIN (the plugin .so), AGS_DATA (Data/). Needs no display."""
import os
import unittest

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader

from agstest import read
from artgallerysubmap import vtkSubmapMesh

LoadPlugin(os.environ["AGS_PLUGIN"], remote=False, ns=globals())
PARAMETERS = ("ElementSize", "AngleTolerance", "DiagramType", "AngleWeight", "LengthWeight", "SmoothHoleSplits",
              "SmoothingThreshold", "SmoothingIterations", "ComputeQuality")


class SubmapMeshInParaView(unittest.TestCase):
    def test_menu_and_ports(self):
        prototype = servermanager.ProxyManager().GetPrototypeProxy("filters", "SubmapMesh")
        self.assertEqual(prototype.GetXMLLabel(), "Submap Mesh")
        menu = prototype.GetHints().FindNestedElementByName("ShowInMenu")
        self.assertEqual(menu.GetAttribute("category"), "Art Gallery Submap")
        self.assertEqual([prototype.GetOutputPortName(p) for p in range(prototype.GetNumberOfOutputPorts())],
                         ["Mesh", "Partition"])

    def test_outputs_equal_the_vtk_filter(self):
        face = XMLPolyDataReader(FileName=[os.path.join(os.environ["AGS_DATA"], "plate_two_slots.vtp")])
        mesh = SubmapMesh(Input=face, ElementSize=5.0)  # noqa: F821 (defined by LoadPlugin)
        for name in PARAMETERS:
            self.assertIn(name, mesh.ListProperties())
        mesh.UpdatePipeline()
        expected = vtkSubmapMesh()
        expected.SetInputData(read("plate_two_slots"))
        expected.SetElementSize(5.0)
        expected.Update()
        for port in (0, 1):
            data = servermanager.Fetch(mesh, idx=port)
            self.assertGreater(data.GetNumberOfCells(), 0)
            self.assertEqual(data.GetNumberOfPoints(), expected.GetOutput(port).GetNumberOfPoints())
            self.assertEqual(data.GetNumberOfCells(), expected.GetOutput(port).GetNumberOfCells())
        quads = servermanager.Fetch(mesh).GetFieldData().GetArray("QuadCount").GetValue(0)
        self.assertEqual(quads, expected.GetOutput().GetNumberOfPolys())


if __name__ == "__main__":
    unittest.main()
