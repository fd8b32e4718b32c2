#!/usr/bin/env bash
# The main demo: installs what is missing, builds Gnomon (Release, into build/), renders the
# default courtyard headlessly with gnomon-render (printing its --json line), then runs the
# courtyard walkthrough: in a window when a display is available, else headless through
# OSMesa to numbered PNGs in frames/.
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

walkthrough_headless() {
  build/demo/courtyard --headless --frames 60 --out frames/ --json
  echo "run-main: walkthrough frames: $root/frames/frame_0000.png .. frame_0059.png"
}

walkthrough() {
  if [[ ! -x build/demo/courtyard ]]; then
    echo "run-main: build/demo/courtyard was not built (GLFW, OSMesa or Dear ImGui missing?)" >&2
    return 1
  fi
  if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
    # Exit status 2: the display could not be opened after all; go headless instead.
    local status=0
    build/demo/courtyard || status=$?
    if ((status == 2)); then
      walkthrough_headless
    else
      return "$status"
    fi
  else
    walkthrough_headless
  fi
}

setup
build
render_courtyard
walkthrough
