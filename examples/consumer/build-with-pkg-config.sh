#!/usr/bin/env bash
# Builds the consumer with a plain compiler command line and pkg-config, no CMake:
#   examples/consumer/build-with-pkg-config.sh <gnomon install prefix> <output binary>
# Uses $CXX (default c++). The module's headers need C++20.
set -euo pipefail

if [[ $# -ne 2 ]]; then
  echo "usage: $0 <gnomon install prefix> <output binary>" >&2
  exit 1
fi
prefix="$1"
out="$2"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

# lib/pkgconfig holds gnomon_shadows.pc for a plain prefix; lib64 or lib/<multiarch> elsewhere.
pc_dirs="$(find "$prefix" -name gnomon_shadows.pc -printf '%h:')"
[[ -n $pc_dirs ]] || { echo "$0: no gnomon_shadows.pc under $prefix" >&2; exit 1; }
export PKG_CONFIG_PATH="$pc_dirs${PKG_CONFIG_PATH:-}"
flags="$(pkg-config --cflags --libs gnomon_shadows)"
# -Wall -Wextra -Werror here also checks that the public headers, included with -I rather than
# as system headers, compile warning-free in a user's build.
# shellcheck disable=SC2086  # the flags are meant to split into words
"${CXX:-c++}" -std=c++20 -O2 -Wall -Wextra -Werror "$here/main.cpp" $flags -o "$out"
