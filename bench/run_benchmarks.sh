#!/usr/bin/env bash
# Prints the benchmark tables: parts per bundled face; stages 1 to 3 on skylines, once with
# the default allocator and once with glibc keeping freed memory (no fresh pages per run);
# stages 1 to 3 once each, cold, on the 10^6 skyline and on 4,000 holes in a 10^5-vertex loop;
# parts and time against CGAL's convex partitions, the skylines' times again with
# transparent huge pages, the interval assignment on 45,000 small components, the mesher's
# transfinite interpolation on 10^6 and 10^7 quads and the four stages on skylines, and the
# quad meshes of the bundled faces against Gmsh's; whether the mesh keeps the element size on
# plates with holes; and how soon Submap Mesh stops after an
# abort request on skylines of 10^5 and 10^6 vertices.
# Usage: bash bench/run_benchmarks.sh [build dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
# Always (incrementally) built: a stale build would print stale numbers.
bash "$here/scripts/build.sh" "$build" > /dev/null
echo "## Parts per bundled face: notch against dent diagram"
echo
PYTHONPATH="$build/python" pvpython "$here/bench/parts_per_face.py" "$here/Data"
echo
echo "## Default allocator"
echo
"$build/bin/BenchStages" 1000000 5 100000 10000 16000
echo
echo "## glibc keeping freed memory (mmap and trim thresholds at 4 GiB)"
echo
GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296 \
  "$build/bin/BenchStages" 1000000 5 100000 10000 16000
echo
echo "## Stages 1 to 3 once each, cold: the 10^6 skyline, 4,000 square holes in a 10^5-vertex loop"
echo
"$build/bin/BenchChain" skyline 1000000
"$build/bin/BenchChain" holes 4000
echo
echo "## Against CGAL's convex partitions"
echo
faces=$(python3 -c "import json, sys; print(' '.join('%s:%s' % (f['name'], f['element_size']) for f in json.load(open(sys.argv[1]))))" "$here/Data/faces.json")
# shellcheck disable=SC2086
"$build/bin/BenchPartitions" "$here/Data" $faces
echo
echo "## Skylines again, malloc backed by transparent huge pages (glibc.malloc.hugetlb=1)"
echo
# A page fault costs microseconds on a virtual machine: fewer, larger pages show how much of
# the time above is the kernel's. CGAL runs in the same process with the same allocator.
GLIBC_TUNABLES=glibc.malloc.hugetlb=1 "$build/bin/BenchPartitions" "$here/Data"
echo
echo "## Interval assignment on many small components"
echo
"$build/bin/BenchIntervals" 45000 5
echo
echo "## Transfinite interpolation on one four-sided face, vtkPolyData output included"
echo
# One process per size, so that each peak memory is its own.
"$build/bin/BenchMesher" tfi-header
"$build/bin/BenchMesher" tfi 1000000 3 2> /dev/null
"$build/bin/BenchMesher" tfi 10000000 1 2> /dev/null
echo
echo "## The four stages on skylines"
echo
"$build/bin/BenchMesher" skylines 100000 3
echo
echo "## Abort: how soon Submap Mesh returns after a request"
echo
"$build/bin/BenchAbort" 100000 10 0.1 0.3 0.6 1 1.5 2 2.5 3
"$build/bin/BenchAbort" 1000000 10 0.3 1 2 4 6 8 10 12 14 16
echo
echo "## Quad meshes against Gmsh's"
echo
# Gmsh (python3-gmsh, installed by scripts/setup.sh) runs in pvpython's process; every mesh
# is judged by Testing/Python/meshcheck.py.
PYTHONPATH="$build/python" pvpython "$here/bench/compare_gmsh.py" --data "$here/Data"
echo
echo "## The element size kept on plates with holes"
echo
PYTHONPATH="$build/python" pvpython "$here/bench/plate_sizes.py"
echo
echo "## Many faces in one call: threads, then MPI ranks"
echo
PYTHONPATH="$build/python" pvpython "$here/bench/many_faces.py" --faces 10000 --repeat 3 --data "$here/Data"
# As root, Open MPI needs its two variables; --bind-to none: a rank bound to a busy core is slowed.
OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 PYTHONPATH="$build/python" \
  mpiexec -n 2 --oversubscribe --bind-to none pvbatch --symmetric "$here/bench/many_faces.py" \
  --faces 10000 --repeat 3 --ranks --data "$here/Data"
