#!/usr/bin/env bash
# Installs the Debian packages Gnomon builds with, only those that are missing.
# Usage: scripts/setup-debian.sh [EXTRA_PACKAGE...]
# As root it runs apt-get; otherwise it prints the exact install command and exits 1.
set -euo pipefail

# tinygltf's header includes nlohmann/json.hpp and the stb headers, hence both below.
packages=(
  cmake g++ make pkg-config ccache  # ccache: scripts/run-sanitizers.sh uses it when present
  libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev libtinyobjloader-dev
  libspng-dev  # PNG writing: 6x faster than stb_image_write (engine/src/io/image_io.cpp)
  libgtest-dev libcli11-dev
  libglfw3-dev libosmesa6-dev libimgui-dev libgl-dev xvfb  # presenters, courtyard demo
  libembree-dev libosmesa6-dev libmeshoptimizer-dev
  libbenchmark-dev libhwy-dev  # gnomon-simd-bench: Google Benchmark, Highway (docs/simd.md)
  clang libclang-rt-14-dev llvm  # scripts/run-sanitizers.sh: sanitizers, libFuzzer, symbolizer
  "$@"
)

if ! command -v dpkg-query >/dev/null 2>&1; then
  echo "setup-debian: dpkg-query not found (not Debian?); make sure these are installed:" \
       "${packages[*]}" >&2
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  status="$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)"
  if [[ "$status" != *"install ok installed"* ]]; then
    missing+=("$package")
  fi
done

if ((${#missing[@]} == 0)); then
  echo "setup-debian: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "setup-debian: missing: ${missing[*]}"
if [[ "$(id -u)" -eq 0 ]]; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
else
  echo "setup-debian: not root; install them with:" >&2
  echo "sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi
