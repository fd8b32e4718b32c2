#!/usr/bin/env bash
# The test suite: installs what is missing, builds Gnomon (Release, warnings as errors, into
# build/), runs every test under ctest, then the sanitizer and fuzzing job
# (scripts/run-sanitizers.sh: ASan+UBSan, short libFuzzer runs, TSan). Exits with ctest's
# status, or 1 if only the sanitizer job failed; the last lines say which part failed.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

scripts/setup-debian.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGNOMON_WERROR=ON
cmake --build build -j "$(nproc)"
status=0
ctest --test-dir build --output-on-failure -j 2 || status=$?
if ((status != 0)); then echo "run-tests: FAILED: the Release suite (ctest, status $status)" >&2; fi
if ! scripts/run-sanitizers.sh; then
  echo "run-tests: FAILED: the sanitizer job (scripts/run-sanitizers.sh; its steps above)" >&2
  status=$((status == 0 ? 1 : status))
fi
if ((status == 0)); then echo "run-tests: passed (Release suite and sanitizer job)"; fi
exit "$status"
