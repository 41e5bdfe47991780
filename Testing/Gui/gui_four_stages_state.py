# SPDX-License-Identifier: GPL-3.0-or-later
# Run by the ParaView application at start-up (run_gui.sh): examples/four_stages.pvsm loaded
# as File > Load State does with "Search files under specified directory" (Data/), and a
# screenshot of its layout.
import os

from paraview import servermanager
from paraview.simple import LoadState, SaveScreenshot

LoadState(os.environ["AGS_STATE"], data_directory=os.environ["AGS_DATA"], restrict_to_data_directory=True)
layout = list(servermanager.ProxyManager().GetProxiesInGroup("layouts").values())[-1]
SaveScreenshot(os.environ["AGS_SCREENSHOT"], layout, ImageResolution=[1200, 900])
open(os.environ["AGS_SCREENSHOT"] + ".done", "w").close()
