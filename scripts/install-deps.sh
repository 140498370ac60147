#!/usr/bin/env bash
# Installs every Debian 12 package that WireMesh Workbench needs to build, test
# and run its GUI. Idempotent: packages already present are skipped by apt.
# Must run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # Qt6: widgets, OpenGL widgets, charts (report plots), SVG (plot export), tests
  qt6-base-dev qt6-base-dev-tools libqt6opengl6-dev libqt6svg6-dev qt6-charts-dev
  libgl-dev libglx-dev libegl-dev
  # geometry and numerics
  libvtk9-dev libeigen3-dev libopenmesh-dev libceres-dev libsuitesparse-dev libtbb-dev
  # an optimized BLAS under CHOLMOD's supernodal factorizations (the Newton stage, Ceres): libceres
  # pulls in ATLAS's generic build, and OpenBLAS's alternative (priority 90 against 35) takes over;
  # a 15k-vertex Newton factorization 0.68–0.81 s -> 0.46 s. The serial build: the pthread and
  # OpenMP builds' threads compete with the solver's own (the OpenMP one took 2.3 s).
  libopenblas0-serial
  # fabrication: DXF through dxflib; ezdxf (Debian's python3) reads it back in tests; GNU parallel runs sweep shards
  libdxflib-dev python3-ezdxf parallel
  # headless GL for GUI tests
  xvfb xauth libgl1-mesa-dri mesa-utils
  # the fuzz preset: clang with libFuzzer and its OpenMP runtime
  clang libomp-dev
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
