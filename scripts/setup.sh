#!/usr/bin/env bash
# Installs what is missing (Debian 12 packages, a Python venv for postprocess) and builds sisph
# into build/ (BUILD_DIR overrides; BUILD_TYPE, default Release; extra CMake args in CMAKE_ARGS).
#   scripts/setup.sh [--with-paraview]
# --with-paraview also installs ParaView (pvpython) and xvfb, for postprocess/render.py (not by
# default: several hundred MB).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"

with_paraview=0
for arg in "$@"; do
  case "$arg" in
    --with-paraview) with_paraview=1 ;;
    -h|--help) sed -n '2,6p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup.sh: unknown option '$arg' (usage: scripts/setup.sh [--with-paraview])" >&2; exit 2 ;;
  esac
done

packages=(build-essential cmake ninja-build pkg-config git petsc-dev libhypre-dev libopenmpi-dev
          openmpi-bin libhdf5-openmpi-dev libeigen3-dev libyaml-cpp-dev libtrilinos-zoltan-dev
          libgtest-dev nlohmann-json3-dev clang-format python3 python3-venv)
if [ "$with_paraview" -eq 1 ]; then packages+=(paraview xvfb xauth); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# Open MPI refuses to run as root unless told; CI and containers run as root.
if [ "$(id -u)" -eq 0 ]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

# Python environment for postprocess/ (numpy, h5py, matplotlib from PyPI).
if [ "${SISPH_SKIP_PYTHON:-0}" != 1 ] && [ ! -x .venv/bin/python ]; then
  python3 -m venv .venv
  .venv/bin/pip install -q --upgrade pip >/dev/null
  .venv/bin/pip install -q numpy h5py matplotlib
fi

build=${BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" ${CMAKE_ARGS:-} >/dev/null
cmake --build "$build" -j "$(nproc)"
