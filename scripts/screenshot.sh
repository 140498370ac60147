#!/usr/bin/env bash
# Renders the workbench once under Xvfb and saves docs/images/workbench.png.
# Usage: scripts/screenshot.sh [PROJECT-OR-MESH [OUTPUT.png [DOCK]]]   (DOCK: e.g. dockAnalysis)
# WM_SCREEN=WIDTHxHEIGHT sets the virtual screen (default 1366x768, a laptop;
# the window opens at 90% of it, as on a real screen).
# Without an argument it shows the headless demo's vase design (a cylindrical
# net from the zig-zag tool), as in the README.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/images
file="${1:-}"
if [ -z "$file" ]; then
  tmp=$(mktemp -d)
  build/release/bin/wiremesh-cli demo --example vase -o "$tmp" >/dev/null
  file="$tmp/vase.wmd"
fi
out="${2:-docs/images/workbench.png}"
dock=()
[ -n "${3:-}" ] && dock=(--raise-dock "$3")
screen="${WM_SCREEN:-1366x768}"
# A fresh settings folder: no saved layout, no autosave left by another run.
export XDG_CONFIG_HOME="$(mktemp -d)" XDG_DATA_HOME="$(mktemp -d)"
xvfb-run -a -s "-screen 0 ${screen}x24" build/release/bin/wiremesh --screenshot "$out" "${dock[@]}" "$file"
