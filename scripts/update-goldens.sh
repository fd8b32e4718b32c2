#!/usr/bin/env bash
# Rewrites the screenshot tests' golden images (tests/golden/*.png) from the current renderer:
# builds the screenshot tests (Release, into BUILD_DIR, default build/) and runs exactly them
# (ctest -L screenshot) with GNOMON_UPDATE_GOLDENS=1, which makes each case write its golden
# instead of comparing with it. A case that fails its own checks (hand geometry, reference)
# writes nothing. The only way goldens change: a normal run never writes them.
# Usage: scripts/update-goldens.sh [BUILD_DIR]
# Then look at every changed PNG before committing (git status tests/golden).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(realpath -m "${1:-$root/build}")"
cd "$root"

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j "$(nproc)" --target screenshot_test
status=0
GNOMON_UPDATE_GOLDENS=1 ctest --test-dir "$build" -L screenshot --output-on-failure || status=$?
if [[ "$status" -ne 0 ]]; then
  echo "update-goldens: some cases failed (see above); their goldens were not written" >&2
  exit "$status"
fi
echo "update-goldens: goldens in $root/tests/golden; review the changed ones:"
git -C "$root" status --short -- tests/golden || true
