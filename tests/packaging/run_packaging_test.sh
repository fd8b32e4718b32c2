#!/usr/bin/env bash
# Installs the module alone into a prefix, moves the prefix (the package must be relocatable),
# then builds and runs examples/consumer against it twice: with find_package(gnomon) and with
# pkg-config on a plain compiler command line. Once for a static and once for a shared build.
#   run_packaging_test.sh <source dir> <work dir> <cmake> <generator> <c++ compiler>
# Needs no network: the only dependency is the system glm.
set -euo pipefail

if [[ $# -ne 5 ]]; then
  echo "usage: $0 <source dir> <work dir> <cmake> <generator> <c++ compiler>" >&2
  exit 1
fi
src="$1"
work="$2"
cmake="$3"
generator="$4"
cxx="$5"
jobs=2

step() { printf '\n== %s\n' "$*"; }
fail() {
  echo "packaging test: $*" >&2
  exit 1
}
expect_file() { [[ -f "$1" ]] || fail "missing installed file $1"; }

rm -rf "$work"
mkdir -p "$work"

for linkage in static shared; do
  shared=OFF
  [[ $linkage == shared ]] && shared=ON
  build="$work/$linkage/module-build"
  stage="$work/$linkage/stage"
  prefix="$work/$linkage/prefix"

  step "$linkage: configure, build and install the module alone"
  "$cmake" -S "$src" -B "$build" -G "$generator" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX="$stage" -DBUILD_SHARED_LIBS="$shared" \
    -DGNOMON_BUILD_ENGINE=OFF -DGNOMON_BUILD_DEMO=OFF -DGNOMON_BUILD_TOOLS=OFF \
    -DGNOMON_BUILD_TESTS=OFF -DGNOMON_BUILD_BENCH=OFF
  "$cmake" --build "$build" -j "$jobs"
  "$cmake" --install "$build"
  mv "$stage" "$prefix"

  step "$linkage: installed layout"
  if [[ $linkage == static ]]; then
    expect_file "$prefix/lib/libgnomon_shadows.a"
    [[ ! -e "$prefix/lib/libgnomon_shadows.so" ]] || fail "static build installed a .so"
  else
    expect_file "$prefix/lib/libgnomon_shadows.so.0.1.0"
    [[ -L "$prefix/lib/libgnomon_shadows.so" ]] || fail "no libgnomon_shadows.so link"
    [[ ! -e "$prefix/lib/libgnomon_shadows.a" ]] || fail "shared build installed a .a"
  fi
  for h in "$src"/shadows/include/gnomon/*.h; do
    expect_file "$prefix/include/gnomon/$(basename "$h")"
  done
  extra="$(find "$prefix/include" -type f ! -path "$prefix/include/gnomon/*.h")"
  [[ -z $extra ]] || fail "unexpected installed headers: $extra"
  for f in gnomonConfig.cmake gnomonConfigVersion.cmake gnomonTargets.cmake; do
    expect_file "$prefix/lib/cmake/gnomon/$f"
  done
  expect_file "$prefix/lib/pkgconfig/gnomon_shadows.pc"
  ! grep -q "gnomon_warnings" "$prefix/lib/cmake/gnomon/gnomonTargets.cmake" ||
    fail "the build-only target gnomon_warnings leaked into the installed package"

  step "$linkage: find_package version and component rules"
  probe() {  # <version> <components> <expect found 0|1>
    "$cmake" -S "$src/tests/packaging/version_probe" -B "$work/$linkage/probe" \
      -DCMAKE_PREFIX_PATH="$prefix" -DPROBE_VERSION="$1" -DPROBE_COMPONENTS="$2" \
      -DPROBE_EXPECT_FOUND="$3" >/dev/null
    rm -rf "$work/$linkage/probe"
  }
  probe 0.1 "" 1
  probe 0.1.0 shadows 1
  probe 0.2 "" 0  # newer than installed
  probe 1.0 "" 0  # another major version
  probe "" engine 0  # not a component of the installed package

  step "$linkage: examples/consumer with find_package(gnomon)"
  "$cmake" -S "$src/examples/consumer" -B "$work/$linkage/consumer-cmake" -G "$generator" \
    -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix"
  "$cmake" --build "$work/$linkage/consumer-cmake" -j "$jobs"
  "$work/$linkage/consumer-cmake/gnomon_consumer"

  step "$linkage: examples/consumer with pkg-config"
  CXX="$cxx" "$src/examples/consumer/build-with-pkg-config.sh" "$prefix" \
    "$work/$linkage/consumer-pkg-config"
  LD_LIBRARY_PATH="$prefix/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" \
    "$work/$linkage/consumer-pkg-config"
  # ldd into a file first: `ldd | grep -q` under pipefail fails at random when grep exits
  # early and ldd dies of SIGPIPE.
  ldd "$work/$linkage/consumer-pkg-config" > "$work/$linkage/ldd.txt"
  if [[ $linkage == static ]]; then
    ! grep -q gnomon "$work/$linkage/ldd.txt" ||
      fail "the static consumer links a shared libgnomon_shadows"
  else
    grep -q "libgnomon_shadows.so.0" "$work/$linkage/ldd.txt" ||
      fail "the shared consumer does not link libgnomon_shadows.so.0"
  fi
done

rm -rf "$work"
step "packaging test passed"
