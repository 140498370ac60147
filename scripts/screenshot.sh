#!/usr/bin/env bash
# Renders the workbench once under Xvfb and saves docs/images/workbench.png.
# Usage: scripts/screenshot.sh [FILE-TO-OPEN]
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/images
xvfb-run -a -s "-screen 0 1400x900x24" build/release/bin/wiremesh --screenshot docs/images/workbench.png "$@"
