# SPDX-License-Identifier: GPL-3.0-or-later
"""Compares a screenshot with its baseline by vtkImageDifference; a missing baseline fails
and says where the screenshot is, to inspect and copy. Usage: pvpython compare_images.py
SCREENSHOT BASELINE (also imported by the pvpython tests that compare screenshots)."""
import os
import sys

from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader

#: vtkImageDifference's thresholded error above which the images differ (the image tests').
IMAGE_ERROR = 10.0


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


def main(screenshot, baseline):
    if not os.path.exists(baseline):
        print("ERROR: no baseline %s: inspect %s and copy it there" % (baseline, screenshot))
        return 1
    error = image_error(screenshot, baseline)
    print("image error %.3f (at most %g) against %s" % (error, IMAGE_ERROR, baseline))
    return 0 if error <= IMAGE_ERROR else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
