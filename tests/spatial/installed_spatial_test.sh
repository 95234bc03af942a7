#!/usr/bin/env bash
# Hexforge::spatial as a third party sees it: install this build tree to a scratch prefix,
# build tests/spatial/installed_consumer against it with find_package(Hexforge), run it.
#
# usage: installed_spatial_test.sh BUILD_DIR CONSUMER_SOURCE_DIR CXX_COMPILER [LAUNCHER [SANITIZE]]
# SANITIZE=ON (a HEXFORGE_SANITIZE build): the static library is instrumented, so the
# consumer links the sanitizer runtimes too.
set -euo pipefail
build="$1" consumer="$2" cxx="$3" launcher="${4:-}" sanitize="${5:-OFF}"
work="$(mktemp -d "${TMPDIR:-/tmp}/hexforge-spatial-sdk.XXXXXX")"
trap 'rm -rf "$work"' EXIT

cmake --install "$build" --prefix "$work/sdk" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
[ -e "$work/sdk/include/hexforge/spatial/triangle_bvh.hpp" ] || { echo "spatial headers not installed"; exit 1; }
args=(-S "$consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/sdk" -DCMAKE_CXX_COMPILER="$cxx"
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF)
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
[ "$sanitize" = ON ] && args+=(-DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined")
cmake "${args[@]}" >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
"$work/build/spatial_consumer"
