#!/usr/bin/env bash
# Renders the workbench once under Xvfb and saves docs/images/workbench.png.
# Usage: scripts/screenshot.sh [PROJECT-OR-MESH [OUTPUT.png [DOCK]]]   (DOCK: e.g. dockAnalysis)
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
xvfb-run -a -s "-screen 0 1400x900x24" build/release/bin/wiremesh --screenshot "$out" "${dock[@]}" "$file"
