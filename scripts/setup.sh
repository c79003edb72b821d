#!/usr/bin/env bash
# Installs the Debian 12 packages hydrolink needs (only those missing) and the viewer page's npm
# packages, then configures and builds the project in build/ (Release).
#
# Optional environment: HYDROLINK_BUILD_DIR (default: build), HYDROLINK_JOBS (default: nproc).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  build-essential cmake g++
  libeigen3-dev libsdformat-dev libcli11-dev nlohmann-json3-dev libfmt-dev
  libignition-common-dev libignition-physics-dev libignition-plugin-dev
  libignition-transport-dev libignition-msgs-dev ignition-transport-cli
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox
  libcairo2-dev ffmpeg  # `hydrolink render`: overlay text and PNG; MP4 (docs/pictures.md)
  libcivetweb-dev chromium  # `hydrolink view`: its server; the page's tests (docs/viewer.md)
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (docs/python.md)
  libtinyxml2-dev libconsole-bridge-dev
  clang libclang-rt-14-dev libomp-dev  # the fuzz targets (.ci/run, README "Fuzzing")
)

missing=()
for pkg in "${packages[@]}"; do
  dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
done
# Node.js and npm for the viewer's page (web/), from Debian unless a Node.js is already there.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)

if ((${#missing[@]} > 0)); then
  echo "setup: installing missing packages: ${missing[*]}"
  sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 || {
      echo "setup: not root and sudo is not available; install these as root: ${missing[*]}" >&2
      exit 1
    }
    sudo=(sudo)
  fi
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The viewer page's packages (three.js; playwright-core for its tests), as web/package-lock.json
# pins them.
if [[ ! -d web/node_modules/three || web/package-lock.json -nt web/node_modules/.package-lock.json ]]; then
  npm ci --prefix web --no-audit --no-fund
fi

build_dir="${HYDROLINK_BUILD_DIR:-build}"
jobs="${HYDROLINK_JOBS:-$(nproc)}"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build_dir" -j"$jobs"
