# SPDX-License-Identifier: GPL-3.0-or-later
"""Compares a screenshot with its baseline: vtkImageDifference's thresholded error, and the
share of pixels whose colour would have to change for the two images to hold the same
colours in the same amounts. vtkImageDifference forgives any pixel a colour change below its
threshold (105, summed over the channels), so a whole face redrawn in a neighbouring
colour of the VirtualFaceColor table passed it; the colours' shares see that. A missing
baseline fails and says where the screenshot is, to inspect and copy. Usage: pvpython
compare_images.py SCREENSHOT BASELINE (also imported by the pvpython tests that compare
screenshots; Testing/Cxx/AgsRenderTest.h checks the C++ tests' images alike)."""
import os
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

#: vtkImageDifference's thresholded error above which the images differ (the image tests').
IMAGE_ERROR = 10.0
#: The share of pixels whose colour may change (edges drawn a pixel over; a face recoloured
#: is a few percent of the image at least).
COLOUR_SHARE_DIFFERENCE = 0.005


def png(path):
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def image_error(screenshot, baseline):
    """vtkImageDifference's thresholded error between the two PNG files."""
    difference = vtkImageDifference()
    difference.SetInputData(png(screenshot))
    difference.SetImageData(png(baseline))
    difference.Update()
    return difference.GetThresholdedError()


def colour_shares(path):
    """Each colour's share of the image's pixels, by colour at 5 bits a channel."""
    rgb = vtk_to_numpy(png(path).GetPointData().GetScalars())[:, :3].astype(numpy.int64) >> 3
    colours, counts = numpy.unique((rgb[:, 0] << 10) | (rgb[:, 1] << 5) | rgb[:, 2], return_counts=True)
    return dict(zip(colours.tolist(), (counts / len(rgb)).tolist()))


def colour_share_difference(screenshot, baseline):
    """The share of pixels whose colour must change for the two images' colour counts to agree:
    0 for the same colours in the same amounts, 1 for no colour in common."""
    shot, base = colour_shares(screenshot), colour_shares(baseline)
    return 0.5 * sum(abs(shot.get(colour, 0.0) - base.get(colour, 0.0)) for colour in shot.keys() | base.keys())


def mismatch(screenshot, baseline):
    """Why the screenshot does not look as its baseline, or None when it does."""
    if not os.path.exists(baseline):
        return "no baseline %s: inspect %s and copy it there" % (baseline, screenshot)
    error = image_error(screenshot, baseline)
    if error > IMAGE_ERROR:
        return "image error %.3f (at most %g) against %s; see %s" % (error, IMAGE_ERROR, baseline, screenshot)
    shift = colour_share_difference(screenshot, baseline)
    if shift > COLOUR_SHARE_DIFFERENCE:
        return "%.2f %% of the pixels in other colours than %s's (at most %.2f %%); see %s" % (
            100 * shift, baseline, 100 * COLOUR_SHARE_DIFFERENCE, screenshot)
    return None


def main(screenshot, baseline):
    why = mismatch(screenshot, baseline)
    print("ERROR: " + why if why else "%s looks as %s" % (screenshot, baseline))
    return 1 if why else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
