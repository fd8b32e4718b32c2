#!/usr/bin/env bash
# The test suite: installs what is missing, builds Gnomon (Release, warnings as errors, into
# build/) and runs every test under ctest. Exits with ctest's status.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGNOMON_WERROR=ON
cmake --build build -j "$(nproc)"
status=0
ctest --test-dir build --output-on-failure -j 2 || status=$?
exit "$status"
