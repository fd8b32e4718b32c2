#!/usr/bin/env bash
# The sanitizer and fuzzing job (issue 9), with clang from Debian:
#   1. build-asan/: the tests built with AddressSanitizer + UndefinedBehaviorSanitizer (-O1)
#      and run under ctest;
#   2. the libFuzzer targets (fuzz/), built in the same tree (its code carries the fuzzer's
#      coverage instrumentation too, which saves a third build of everything), each run for
#      FUZZ_SECONDS (default 25) from a copy of its seed corpus in tests/fuzz_corpus/;
#   3. build-tsan/: the job system tests and full frames at 1, 2 and 8 threads (the
#      determinism test) built with ThreadSanitizer and run.
# Exits non-zero if any step fails; prints each step's time. Usage: scripts/run-sanitizers.sh
# (SANITIZER_STEPS="asan fuzz" runs only those steps; fuzz needs asan's build.)
# (Each step returns its own status: `set -e` does not apply inside a function run as a
# condition, so every command that can fail says `|| return 1`.)
#
# Not run here, and why:
# - presenters, the courtyard demo, screenshots and hybrid mode (OSMesa/llvmpipe or GLFW):
#   Mesa itself is not instrumented, leaks at exit by LeakSanitizer's count and is far too slow
#   under these runtimes for the time budget; their own logic is tested in the Release suite;
# - the Embree agreement tests: Embree (and its TBB threads) is a prebuilt library, which is
#   only the reference there; the module's side of them runs in the other tests;
# - packaging (cmake --install and a consumer build: nothing to sanitize);
# - RobustCli.LargeImage8192Squared (an 8192^2 frame: tens of seconds under ASan; the 4096^2
#   module test runs instead) and SteadyStateFrame.* (skip themselves: the sanitizer owns
#   operator new).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
fuzz_seconds="${FUZZ_SECONDS:-25}"
jobs="$(nproc)"
status=0

if ! command -v clang++ >/dev/null 2>&1; then
  echo "run-sanitizers: clang++ not found (scripts/setup-debian.sh installs clang)" >&2
  exit 1
fi

step_start=0
begin() {
  step_start=$(date +%s)
  echo "run-sanitizers: == $1"
}
end() {
  echo "run-sanitizers: == $1: $2 after $(($(date +%s) - step_start)) s"
}

# Common configuration: clang, -O1 with debug info, no -Werror (clang's warnings differ from the
# Release build's gcc; this job is about run-time checks), only what the tests need.
configure() {
  local dir="$1" flags="$2" link="$3"
  shift 3
  mkdir -p "$dir"
  # ccache (when installed) makes a rerun on the same machine rebuild only what changed.
  local launcher=()
  if command -v ccache >/dev/null 2>&1; then
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  fi
  cmake -S . -B "$dir" "${launcher[@]}" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$flags -fno-omit-frame-pointer" \
    -DCMAKE_EXE_LINKER_FLAGS="$link" -DCMAKE_SHARED_LINKER_FLAGS="$link" \
    -DGNOMON_WERROR=OFF -DGNOMON_BUILD_BENCH=OFF -DGNOMON_BUILD_TOOLS=OFF -DGNOMON_INSTALL=OFF \
    "$@" >"$dir/sanitizers-configure.log" 2>&1 ||
    { cat "$dir/sanitizers-configure.log" >&2; return 1; }
}

# Test executables of a configured tree, minus those that need a GL stack or are not ours.
excluded_targets='^(osmesa_presenter|shader_source|courtyard_.*|screenshot|hybrid_.*|gl_camera|embree_.*)_test$'
test_targets() {
  local help
  help="$(cmake --build "$1" --target help)"
  sed -n 's/^\.\.\. \(.*_test\)$/\1/p' <<<"$help" | grep -Ev "$excluded_targets" || true
}
has_target() {
  local help
  help="$(cmake --build "$1" --target help)"
  grep -qx "\.\.\. $2" <<<"$help"
}
build() {
  local dir="$1"
  shift
  cmake --build "$dir" -j "$jobs" --target "$@" >"$dir/sanitizers-build.log" 2>&1 ||
    { tail -50 "$dir/sanitizers-build.log" >&2; return 1; }
}

# --- 1. AddressSanitizer + UndefinedBehaviorSanitizer (and the fuzzers' coverage) --------
asan() {
  local san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined"
  # The brute-force reference is the yardstick, not the code under test: built optimised and
  # uninstrumented, it keeps the asset-scene comparisons to seconds instead of minutes each.
  configure build-asan "$san" "-fsanitize=address,undefined" -DGNOMON_BUILD_DEMO=ON \
    -DGNOMON_BUILD_FUZZ=ON "-DGNOMON_REFERENCE_COMPILE_OPTIONS=-fno-sanitize=all;-O2" || return 1
  local targets
  targets="$(test_targets build-asan | tr '\n' ' ')"
  # shellcheck disable=SC2086 # one word per target
  build build-asan gnomon-render fuzz_gltf_load fuzz_obj_load fuzz_grid_trace $targets || return 1
  # Labels of tests whose programs are not built here (GL, Embree, packaging).
  ASAN_OPTIONS="detect_leaks=1:strict_string_checks=1" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    ctest --test-dir build-asan --output-on-failure -j "$jobs" --timeout 900 --no-tests=error \
    -LE 'present|hybrid|embree|packaging' -E '_NOT_BUILT|RobustCli\.LargeImage8192Squared'
}

# --- 2. libFuzzer: a short bounded run of each target from its seed corpus ----------------
fuzz() {
  local failed=0 target seeds work log
  for target in gltf_load:gltf obj_load:obj grid_trace:grid_trace; do
    seeds="tests/fuzz_corpus/${target#*:}"
    work="build-asan/fuzz-corpus/${target#*:}"
    log="build-asan/fuzz_${target%%:*}.log"
    mkdir -p "$work" build-asan/fuzz-artifacts
    echo "run-sanitizers: fuzz_${target%%:*} for ${fuzz_seconds} s"
    # New inputs go to the work copy (first directory), crashes to build-asan/fuzz-artifacts/.
    # Disagreements with the reference are reported, not fatal, in this short run (see
    # fuzz/fuzz_grid_trace.cpp); crashes, sanitizer reports and broken invariants fail it.
    GNOMON_FUZZ_DISAGREEMENTS=report \
      "build-asan/fuzz/fuzz_${target%%:*}" "$work" "$seeds" -max_total_time="$fuzz_seconds" \
      -max_len=16384 -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
      -artifact_prefix=build-asan/fuzz-artifacts/ </dev/null >"$log" 2>&1 ||
      { failed=1; tail -60 "$log" >&2; }
    grep -E '^stat::number_of_executed_units|disagreement' "$log" | head -5 || true
  done
  return "$failed"
}

# --- 3. ThreadSanitizer: the job system, and full frames at 8 threads ---------------------
tsan() {
  configure build-tsan "-fsanitize=thread" "-fsanitize=thread" -DGNOMON_BUILD_DEMO=OFF || return 1
  local targets="job_system_test determinism_test"
  if has_target build-tsan async_scheduler_test; then targets="$targets async_scheduler_test"; fi
  # shellcheck disable=SC2086
  build build-tsan $targets || return 1
  local failed=0 t exe
  for t in $targets; do
    exe="$(find build-tsan/tests -type f -name "$t" -perm -u+x | head -1)"
    echo "run-sanitizers: TSan $t"
    TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1" "$exe" --gtest_brief=1 || failed=1
  done
  return "$failed"
}

total_start=$(date +%s)
failed_steps=()
for step in ${SANITIZER_STEPS:-asan fuzz tsan}; do
  begin "$step"
  if "$step"; then
    end "$step" "passed"
  else
    end "$step" "FAILED"
    status=1
    failed_steps+=("$step")
  fi
done
if ((status == 0)); then
  echo "run-sanitizers: all steps passed in $(($(date +%s) - total_start)) s"
else
  echo "run-sanitizers: FAILED: ${failed_steps[*]} after $(($(date +%s) - total_start)) s" >&2
fi
exit "$status"
