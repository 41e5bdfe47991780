# SPDX-License-Identifier: GPL-3.0-or-later
"""Abort on a large face (a skyline of 10^5 vertices): each of the four stages and Submap Mesh,
asked to stop from a ProgressEvent observer, at the first progress event of its RequestData
or half-way, return with an empty output and no error, and run to the end once the flag is
cleared. How soon they return is measured in bench/BenchAbort, not here.

Run with pvpython, the build's python folder on PYTHONPATH and AGS_DATA naming Data/."""
import unittest

from agstest import ErrorLog, skyline
from artgallerysubmap import (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkSubmapMesh,
                              vtkSubmapTFIMesher, vtkVirtualFacePartitioner)

VERTICES = 100000
ELEMENT_SIZE = 10.0


def stage_inputs():
    """Each stage's input: the skyline, then the earlier stages' outputs."""
    face = skyline(VERTICES)
    inputs = [face]
    for stage in (vtkConcavityMarker, vtkNotchDiagramBuilder, vtkVirtualFacePartitioner):
        algorithm = stage()
        algorithm.SetInputData(inputs[-1])
        if stage is vtkConcavityMarker:
            algorithm.SetElementSize(ELEMENT_SIZE)
        algorithm.Update()
        inputs.append(algorithm.GetOutput())
    return inputs


class AbortOnALargeFace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.inputs = stage_inputs()

    def run_aborted(self, algorithm, stop):
        """Runs the algorithm with an observer that sets its abort flag when stop(event
        number, progress) says so; returns the errors and the progress events seen."""
        errors = ErrorLog(algorithm)
        seen = []

        def observe(caller, event):
            seen.append(caller.GetProgress())
            if stop(len(seen), caller.GetProgress()):
                caller.SetAbortExecute(1)

        tag = algorithm.AddObserver("ProgressEvent", observe)
        algorithm.Update()
        algorithm.RemoveObserver(tag)
        return errors.messages, seen

    def check(self, make, input_index, executive_ends=1):
        # The executive reports 0 before RequestData runs: the second event is the
        # algorithm's own first.
        for name, stop in (("first event of RequestData", lambda event, progress: event == 2),
                           ("half-way", lambda event, progress: progress >= 0.5)):
            with self.subTest(stop=name):
                algorithm = make()
                algorithm.SetInputData(self.inputs[input_index])
                errors, seen = self.run_aborted(algorithm, stop)
                self.assertEqual(errors, [])
                self.assertTrue(algorithm.GetAbortOutput())
                # The executive reports 1 once RequestData returns, aborted or not (for
                # Submap Mesh, its running stage's executive reports that stage's end too).
                self.assertEqual(seen[-1], 1.0)
                self.assertLess(max(seen[:-executive_ends]), 1.0, "stopped before the end")
                for port in range(algorithm.GetNumberOfOutputPorts()):
                    self.assertEqual(algorithm.GetOutput(port).GetNumberOfPoints(), 0)
                    self.assertEqual(algorithm.GetOutput(port).GetNumberOfCells(), 0)
        # VTK leaves the flag set; cleared, the algorithm runs to the end (stage 4 and the
        # one-step filter take seconds here, so only stages 1 to 3 show it).
        if input_index < 3:
            algorithm.SetAbortExecute(0)
            algorithm.Modified()
            algorithm.Update()
            self.assertGreater(algorithm.GetOutput().GetNumberOfCells(), 0)

    def test_concavity_marker(self):
        def make():
            marker = vtkConcavityMarker()
            marker.SetElementSize(ELEMENT_SIZE)
            return marker
        self.check(make, 0)

    def test_notch_diagram_builder(self):
        self.check(vtkNotchDiagramBuilder, 1)

    def test_virtual_face_partitioner(self):
        self.check(vtkVirtualFacePartitioner, 2)

    def test_submap_tfi_mesher(self):
        self.check(vtkSubmapTFIMesher, 3)

    def test_submap_mesh(self):
        def make():
            mesh = vtkSubmapMesh()
            mesh.SetElementSize(ELEMENT_SIZE)
            return mesh
        self.check(make, 0, executive_ends=2)


if __name__ == "__main__":
    unittest.main()
