# SPDX-License-Identifier: GPL-3.0-or-later
"""The image tests see colours: a baseline whose largest face colour is redrawn in a
neighbouring one (a change below vtkImageDifference's threshold in every pixel) passes
vtkImageDifference, as it did before the colours' shares were checked, and fails
compare_images.mismatch; the baseline itself matches.

Run with pvpython, AGS_BASELINE naming Data/Baseline/ and AGS_TEMP a writable folder."""
import os
import sys
import unittest

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkIOImage import vtkPNGWriter

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Gui"))
from compare_images import IMAGE_ERROR, image_error, mismatch, png  # noqa: E402

BASELINE = os.path.join(os.environ["AGS_BASELINE"], "VirtualFaces_ortho_mixed.png")
#: Added to each channel of the recoloured face: 3 × 30 = 90, below vtkImageDifference's 105.
SHIFT = 30


class CompareImages(unittest.TestCase):
    def test_a_face_in_a_neighbouring_colour_is_seen(self):
        image = png(BASELINE)
        rgb = vtk_to_numpy(image.GetPointData().GetScalars())
        colours, counts = numpy.unique(rgb[:, :3], axis=0, return_counts=True)
        background = numpy.all(colours == 255, axis=1)
        face = colours[numpy.argmax(numpy.where(background, 0, counts))]
        recoloured = rgb.copy()
        in_face = numpy.all(rgb[:, :3] == face, axis=1)
        recoloured[in_face, :3] = numpy.clip(face.astype(int) - SHIFT, 0, 255)
        self.assertGreater(in_face.mean(), 0.05, "the largest face colour covers a part of the image")
        scalars = numpy_to_vtk(recoloured, deep=True)
        scalars.SetName(image.GetPointData().GetScalars().GetName())
        image.GetPointData().SetScalars(scalars)
        shot = os.path.join(os.environ["AGS_TEMP"], "VirtualFaces_ortho_mixed_recoloured.png")
        writer = vtkPNGWriter()
        writer.SetFileName(shot)
        writer.SetInputData(image)
        writer.Write()
        self.assertLessEqual(image_error(shot, BASELINE), IMAGE_ERROR, "vtkImageDifference alone is blind to it")
        self.assertIsNotNone(mismatch(shot, BASELINE))
        self.assertIsNone(mismatch(BASELINE, BASELINE))


if __name__ == "__main__":
    unittest.main()
