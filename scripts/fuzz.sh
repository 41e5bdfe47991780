#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The long exploratory run of the fuzz target over the core (docs/ROBUSTNESS.md, "A long
# run"): libFuzzer in fork mode for any time budget, going on past crashes, timeouts and
# out-of-memory inputs, its corpus kept from run to run, each failing input written to a
# folder. CI's Core.Fuzz is the short bounded run; this one looks further.
#
# Usage: bash scripts/fuzz.sh [-t SECONDS] [-j JOBS] [-o DIR] [-a] [BUILD_DIR]
#   -t SECONDS  the time budget (default 3600)
#   -j JOBS     fork-mode workers (default: the number of cores)
#   -o DIR      the run's folder (default BUILD_DIR/Testing/Fuzz/long): DIR/corpus grows from
#               run to run, DIR/crashes receives the crash-*, timeout-* and oom-* inputs
#   -a          check every invariant: no inverted or flat quad at all, where Core.Fuzz
#               asks only that the mesh count them (stage 4 still folds some faces with
#               vertices of 190-230 degrees, bug 1)
#   BUILD_DIR   the build with the fuzz target (default build; bash scripts/build.sh makes it)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds=3600
jobs="$(nproc)"
out=""
every_invariant=0
while getopts "t:j:o:a" option; do
  case "$option" in
    t) seconds="$OPTARG" ;;
    j) jobs="$OPTARG" ;;
    o) out="$OPTARG" ;;
    a) every_invariant=1 ;;
    *) sed -n '8,15p' "${BASH_SOURCE[0]}" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
build="$(cd "${1:-$here/build}" && pwd)"
fuzzer="$build/Testing/Fuzz/build/FuzzCore"
seeds="$build/Testing/Fuzz/seeds"
out="${out:-$build/Testing/Fuzz/long}"
if [ ! -x "$fuzzer" ]; then
  echo "no fuzz target at $fuzzer: build first (bash scripts/build.sh $build)" >&2
  exit 1
fi
if [ ! -d "$seeds" ]; then
  (cd "$build" && ctest -R '^Core\.FuzzSeeds$' > /dev/null) || { echo "making the seeds failed" >&2; exit 1; }
fi
mkdir -p "$out/corpus" "$out/crashes"
if [ "$every_invariant" = 0 ]; then
  export AGS_FUZZ_COUNT_INVERSIONS=1
fi
ls "$out/crashes" | sort > "$out/crashes_before.txt"
# Each input within 30 s and 2 GB, as in Core.Fuzz; new inputs go to the first folder. The
# workers' own logs stay in the full log; the terminal gets libFuzzer's progress lines.
"$fuzzer" -fork="$jobs" -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=60 -rss_limit_mb=2048 \
  -artifact_prefix="$out/crashes/" \
  "$out/corpus" "$seeds" "$here/Testing/Fuzz/Regressions" > "$out/last_run.log" 2>&1 &
fuzzing=$!
tail -f --pid="$fuzzing" "$out/last_run.log" 2> /dev/null | grep --line-buffered -E '^#[0-9]+:' || true
wait "$fuzzing" || true
new_inputs=()
mapfile -t new_inputs < <(ls "$out/crashes" | sort | comm -13 "$out/crashes_before.txt" - | grep -E '^(crash|timeout|oom|leak)-' || true)
# libFuzzer also writes slow-unit-* there: inputs that took more than 10 s, not failures.
slow=$(ls "$out/crashes" | sort | comm -13 "$out/crashes_before.txt" - | grep -c '^slow-unit-' || true)
rm "$out/crashes_before.txt"
echo "fuzz.sh: ${seconds} s on $jobs workers; corpus $(ls "$out/corpus" | wc -l) inputs;" \
  "${#new_inputs[@]} new failing inputs and $slow slow ones in $out/crashes (full log: $out/last_run.log)"
# What the new inputs break, each replayed once (the first 100): the invariant, or the
# sanitizer's or libFuzzer's report.
if [ "${#new_inputs[@]}" -gt 0 ]; then
  for input in "${new_inputs[@]:0:100}"; do
    report="$("$fuzzer" -timeout=60 -rss_limit_mb=2048 "$out/crashes/$input" 2>&1 || true)"
    grep -m 1 -E 'invariant broken|ERROR: (AddressSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|runtime error' \
      <<< "$report" || echo "passes when replayed alone"
  done | sed -E 's/==[0-9]+==//' | sort | uniq -c | sort -rn
fi
