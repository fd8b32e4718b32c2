#!/usr/bin/env bash
# The main demo: installs what is missing, builds Gnomon (Release, into build/) and renders the
# default courtyard headlessly with gnomon-render, printing its --json line.
# Usage: scripts/run-main.sh [OUTPUT.png]   (default: courtyard.png in the repository root)
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
output="$(realpath -m "${1:-$root/courtyard.png}")"
cd "$root"

setup() {
  scripts/setup-debian.sh
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j "$(nproc)"
}

render_courtyard() {
  build/demo/gnomon-render --scene assets/courtyard.glb --out-color "$output" --json
  echo "run-main: courtyard image: $output"
}

setup
build
render_courtyard
