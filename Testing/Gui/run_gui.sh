#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A test in the real ParaView application: starts `paraview` (the GUI) under the caller's
# X server with the plugin auto-loaded (PV_PLUGIN_PATH) and SCRIPT run at start-up, waits
# for the screenshot the script saves of the GUI's view, closes the application, and
# compares the screenshot with BASELINE (compare_images.py).
# Usage: run_gui.sh PLUGIN_DIR SCRIPT SCREENSHOT BASELINE [seconds to wait, default 120]
set -u
plugin_dir=$1 script=$2 screenshot=$3 baseline=$4 wait=${5:-120}
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
rm -f "$screenshot" "$screenshot.done"
# Settings of its own, not the user's: no welcome dialog, whose modal loop would stop the
# script (ParaView shows it at start-up when not told otherwise).
config="$(mktemp -d)"
trap 'rm -rf "$config"' EXIT
mkdir -p "$config/ParaView"
printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$config/ParaView/ParaView5.11.0.ini"
export XDG_CONFIG_HOME="$config" PV_PLUGIN_PATH="$plugin_dir" AGS_SCREENSHOT="$screenshot"
log="$screenshot.log"
paraview --script="$script" > "$log" 2>&1 &
pid=$!
for _ in $(seq 1 "$wait"); do
  [ -e "$screenshot.done" ] && break
  kill -0 "$pid" 2> /dev/null || break
  sleep 1
done
kill "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
if [ ! -e "$screenshot.done" ]; then
  echo "ERROR: the ParaView application wrote no screenshot in ${wait} s; its log:"
  cat "$log"
  exit 1
fi
exec pvpython "$here/compare_images.py" "$screenshot" "$baseline"
