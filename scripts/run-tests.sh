#!/usr/bin/env bash
# Installs the dependencies, builds (warnings are errors) and runs every test.
# GUI tests need an OpenGL display: the whole suite runs under xvfb-run with
# Mesa's software renderer unless a display is already there.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh release
export QT_OPENGL=desktop LIBGL_ALWAYS_SOFTWARE=1
if [ -n "${DISPLAY:-}" ]; then
  ctest --preset release -j 2 "$@"
else
  xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -j 2 "$@"
fi
