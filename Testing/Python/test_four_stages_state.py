# SPDX-License-Identifier: GPL-3.0-or-later
"""The state file examples/four_stages.pvsm loads (its data found under AGS_DATA, as on any
machine), shows the four stages in four views of one layout, and looks as its baseline
(Data/Baseline/FourStagesState.png: compare_images.py's image error and colours' shares)."""
import os
import sys
import unittest

from paraview import servermanager, simple

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Gui"))
from compare_images import mismatch  # noqa: E402

STATE = os.path.join(HERE, "..", "..", "examples", "four_stages.pvsm")
BASELINE = os.path.join(os.environ["AGS_BASELINE"], "FourStagesState.png")


class FourStagesState(unittest.TestCase):
    def test_the_state_loads_and_looks_as_its_baseline(self):
        simple.LoadPlugin(os.environ["AGS_PLUGIN"], remote=False, ns=vars(simple))
        simple.LoadState(STATE, data_directory=os.environ["AGS_DATA"], restrict_to_data_directory=True)
        layouts = list(servermanager.ProxyManager().GetProxiesInGroup("layouts").values())
        self.assertEqual(len(layouts), 1)
        views = simple.GetViewsInLayout(layouts[0])
        self.assertEqual(len(views), 4)
        for stage in ("Stage 1", "Stage 2", "Stage 3", "Stage 4"):
            source = simple.FindSource(stage)
            self.assertIsNotNone(source, stage)
            source.UpdatePipeline()
            self.assertGreater(servermanager.Fetch(source).GetNumberOfCells(), 0, stage)
        self.assertGreater(simple.FindSource("Stage 4").FieldData["QuadCount"].GetRange()[0], 400)
        shot = os.path.join(os.environ["AGS_TEMP"], "FourStagesState.png")
        simple.SaveScreenshot(shot, layouts[0], ImageResolution=[1200, 900])
        for view in views:
            simple.Delete(view)  # before exit: left to it, Xvfb's GLX refuses the contexts' order
        simple.RemoveLayout(layouts[0])
        why = mismatch(shot, BASELINE)
        self.assertIsNone(why, why)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
