#!/usr/bin/env bash
# Prints the benchmark tables: stage 1 on skylines of 10^3 .. 10^6 vertices, once with the
# default allocator and once with glibc keeping freed memory (no fresh pages per run).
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
"$build/bin/BenchStages" 1000000 5 100000 10000
echo
echo "## glibc keeping freed memory (mmap and trim thresholds at 4 GiB)"
echo
GLIBC_TUNABLES=glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=4294967296 \
  "$build/bin/BenchStages" 1000000 5 100000 10000
echo
echo "## Against CGAL's convex partitions"
echo
faces=$(python3 -c "import json, sys; print(' '.join('%s:%s' % (f['name'], f['element_size']) for f in json.load(open(sys.argv[1]))))" "$here/Data/faces.json")
# shellcheck disable=SC2086
"$build/bin/BenchPartitions" "$here/Data" $faces
