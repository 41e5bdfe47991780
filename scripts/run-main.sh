#!/usr/bin/env bash
# Set-up, build, then the main job on a bundled face: the four stages through the plugin in
# pvpython, writing each stage's output, the quad mesh as .vtu and .vtp, PNG screenshots of
# stages 1, 3 and 4, and printing the mesh's quality summary.
# Usage: bash scripts/run-main.sh [face.vtp] [element size] [output dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
face="${1:-$here/Data/bracket_fillet.vtp}"
size="${2:-4}"
out="${3:-$here/build/output}"
bash "$here/scripts/build.sh" "$here/build"
mkdir -p "$out"
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  pvpython "$here/scripts/run_face.py" \
    "$here/build/lib/paraview-5.11/plugins/ArtGallerySubmap/ArtGallerySubmap.so" \
    "$face" "$size" "$out"
