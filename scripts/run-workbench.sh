#!/usr/bin/env bash
# Installs the dependencies, builds, and runs the main job: the workbench opens
# on the built-in example. Without a display it runs the headless demo through
# wiremesh-cli and says where it wrote its output.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
bin=build/release/bin
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$bin/wiremesh" "$@"
else
  echo "No display found: running the headless demo instead of the workbench."
  "$bin/wiremesh-cli" demo -o "${WM_DEMO_DIR:-wiremesh-demo}"
fi
