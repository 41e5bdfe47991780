# SPDX-License-Identifier: GPL-3.0-or-later
"""Meshes a face at a range of element sizes and plots, against the size, the quad count,
the time of the four stages and the smallest scaled Jacobian (matplotlib, Debian
python3-matplotlib); prints the table too.

Usage: pvpython examples/sweep_element_size.py [FACE.vtp] [OUTPUT.png] [--sizes 2,3,4,6,8]
       [--plugin PLUGIN.so]   (defaults: Data/bracket_fillet.vtp, build/output/sweep.png)"""
import argparse
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")  # files only: no window, also under pvpython without a display
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)
from export_mesh import DEFAULT_PLUGIN  # noqa: E402


def sweep(face_file, sizes, plugin):
    """(size, quads, seconds, min scaled Jacobian) per size: a fresh pipeline each, its
    update timed from the reader's output."""
    from paraview import servermanager, simple
    simple.LoadPlugin(plugin, remote=False, ns=vars(simple))
    reader = simple.XMLPolyDataReader(FileName=[face_file])
    reader.UpdatePipeline()
    rows = []
    for size in sizes:
        marker = simple.ConcavityMarker(Input=reader, ElementSize=size)
        mesher = simple.SubmapTFIMesher(Input=simple.VirtualFacePartitioner(Input=simple.NotchDiagramBuilder(Input=marker)))
        start = time.perf_counter()
        mesher.UpdatePipeline()
        seconds = time.perf_counter() - start
        fields = servermanager.Fetch(mesher).GetFieldData()
        rows.append((size, int(fields.GetArray("QuadCount").GetTuple1(0)), seconds,
                     fields.GetArray("MinScaledJacobian").GetTuple1(0)))
    return rows


def plot(rows, title, path):
    sizes = [r[0] for r in rows]
    figure, axes = plt.subplots(1, 3, figsize=(12, 3.6))
    for axis, column, label in zip(axes, (1, 2, 3), ("quads", "time of the four stages (ms)", "min scaled Jacobian")):
        axis.plot(sizes, [r[column] * (1e3 if column == 2 else 1) for r in rows], "o-")
        axis.set_xlabel("ElementSize")
        axis.set_ylabel(label)
        axis.grid(True, alpha=0.3)
    axes[0].set_yscale("log")
    axes[2].set_ylim(0.0, 1.05)
    figure.suptitle(title)
    figure.tight_layout()
    figure.savefig(path, dpi=100)
    plt.close(figure)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("face", nargs="?", default=os.path.join(ROOT, "Data", "bracket_fillet.vtp"))
    parser.add_argument("output", nargs="?", default=os.path.join(ROOT, "build", "output", "sweep.png"))
    parser.add_argument("--sizes", default="2,3,4,6,8", help="comma-separated element sizes")
    parser.add_argument("--plugin", default=os.environ.get("AGS_PLUGIN", DEFAULT_PLUGIN))
    args = parser.parse_args()
    rows = sweep(args.face, [float(s) for s in args.sizes.split(",")], args.plugin)
    print("| ElementSize | quads | ms | min scaled Jacobian |")
    print("|---:|---:|---:|---:|")
    for size, quads, seconds, jacobian in rows:
        print("| %g | %d | %.1f | %.3f |" % (size, quads, 1e3 * seconds, jacobian))
    os.makedirs(os.path.dirname(os.path.abspath(args.output)), exist_ok=True)
    plot(rows, os.path.basename(args.face), args.output)
    print("wrote " + args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
