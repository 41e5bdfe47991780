# SPDX-License-Identifier: GPL-3.0-or-later
"""Draws the documentation's pictures (docs/images/, shown in README.md, docs/USER_GUIDE.md and
docs/MESHER.md) from the bundled faces through the built plugin, with scripts/run_face.py's
views: rerun it whenever a stage's output or its default colours change, and look at the
pictures before committing them. The four stages' layout, four_stages.png, is
examples/four_stages.py's.
Usage: PYTHONPATH=build/python pvpython scripts/docs_images.py [PLUGIN.so] [OUTPUT_DIR]
(the build's python folder for the sized plus, which is a test's face)"""
import os
import sys

from paraview import simple

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path[:0] = [HERE, os.path.join(ROOT, "examples"), os.path.join(ROOT, "Testing", "Python")]
import run_face  # noqa: E402
from export_mesh import DEFAULT_PLUGIN  # noqa: E402

#: (picture, bundled face, ElementSize, stage shown: 0 marked, 2 partition, 3 mesh, size in pixels)
PICTURES = [
    ("bracket_fillet_marked.png", "bracket_fillet", 8, 0, run_face.RESOLUTION),
    ("bracket_fillet_partition.png", "bracket_fillet", 8, 2, run_face.RESOLUTION),
    ("bracket_fillet_mesh.png", "bracket_fillet", 4, 3, run_face.RESOLUTION),
    ("guide_plate_two_slots_marked.png", "plate_two_slots", 5, 0, run_face.RESOLUTION),
    ("guide_plate_two_slots_partition.png", "plate_two_slots", 5, 2, run_face.RESOLUTION),
    ("guide_plate_two_slots_mesh.png", "plate_two_slots", 5, 3, run_face.RESOLUTION),
    ("mesh_arrow.png", "arrow", 5, 3, [900, 700]),
    ("mesh_ortho_mixed.png", "ortho_mixed", 5, 3, run_face.RESOLUTION),
    ("mesh_plate_circle_hole.png", "plate_circle_hole", 5, 3, [900, 700]),
    ("mesh_real_gmsh_t4_face.png", "real_gmsh_t4_face", 0.01, 3, [900, 700]),
]


def sized_plus():
    """The plus of Python.MesherSizes (test_mesher_sizes.py): one input cell per side, four
    sides with a TargetSize of their own, at its global size."""
    from test_input_boundary import polyline_face
    from test_mesher_sizes import GLOBAL_SIZE, PLUS, SIZES, sides
    face = simple.TrivialProducer(registrationName="sized plus")
    face.GetClientSideObject().SetOutput(
        polyline_face(sides(PLUS), {"TargetSize": [SIZES.get(k, 0.0) for k in range(len(PLUS))]}))
    return face, GLOBAL_SIZE


def draw(face, element_size, stage, png, resolution):
    proxies = run_face.four_stages(face, element_size)
    view = run_face.new_view(resolution)
    if stage == 0:
        run_face.screenshot(view, lambda v: run_face.show_marked(proxies[0], v), png, resolution)
    else:
        run_face.screenshot(view, lambda v: run_face.show_default(proxies[stage], v), png, resolution)
    simple.Delete(view)
    for proxy in reversed(proxies):
        simple.Delete(proxy)
    print("wrote", png)


def main(plugin, out_dir):
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    for png, name, element_size, stage, resolution in PICTURES:
        face = simple.XMLPolyDataReader(FileName=[os.path.join(ROOT, "Data", name + ".vtp")])
        draw(face, element_size, stage, os.path.join(out_dir, png), resolution)
        simple.Delete(face)
    face, element_size = sized_plus()
    draw(face, element_size, 3, os.path.join(out_dir, "mesh_plus_anisotropic.png"), [400, 300])


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_PLUGIN,
         sys.argv[2] if len(sys.argv) > 2 else os.path.join(ROOT, "docs", "images"))
