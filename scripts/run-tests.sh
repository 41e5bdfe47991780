#!/usr/bin/env bash
# Set-up, build, then every test with ctest under a virtual X server.
# Usage: bash scripts/run-tests.sh [build dir]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
bash "$here/scripts/build.sh" "$build"
cd "$build"
# --no-tests=error: a run that executes no test fails.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure --no-tests=error --parallel "$(nproc)"
