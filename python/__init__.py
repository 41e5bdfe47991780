# SPDX-License-Identifier: GPL-3.0-or-later
"""Art Gallery submap meshing filters (the ArtGallerySubmap ParaView plugin's module)."""
from .ArtGallerySubmapFilters import *  # noqa: F401,F403
