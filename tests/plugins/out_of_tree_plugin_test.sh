#!/usr/bin/env bash
# The SDK as a third party sees it: install this build tree to a scratch prefix, build
# plugins/examples/twist against it with find_package(Hexforge), install the plugin into
# its own prefix, and load it through HEXFORGE_PLUGIN_PATH in twist_smoke.
#
# usage: out_of_tree_plugin_test.sh BUILD_DIR EXAMPLE_SOURCE_DIR SMOKE_EXE CXX_COMPILER [LAUNCHER]
set -euo pipefail
build="$1" example="$2" smoke="$3" cxx="$4" launcher="${5:-}"

work="$(mktemp -d "${TMPDIR:-/tmp}/hexforge-out-of-tree.XXXXXX")"
trap 'rm -rf "$work"' EXIT
sdk="$work/sdk" plugin_prefix="$work/acme"

step() { echo "== $*"; }

step "install $build to $sdk"
cmake --install "$build" --prefix "$sdk" >"$work/install.log" || { cat "$work/install.log"; exit 1; }
# <libdir> is lib, or lib/<multiarch> for a /usr prefix: look it up rather than assume.
config="$(find "$sdk" -name HexforgeConfig.cmake -print -quit)"
[ -n "$config" ] || { echo "HexforgeConfig.cmake is not in the installed SDK"; exit 1; }
libdir="$(dirname "$(dirname "$(dirname "$config")")")"
for f in "$sdk/include/hexforge/kernel/plugin.hpp" "$libdir/cmake/Hexforge/HexforgePlugin.cmake" \
         "$libdir/cmake/Hexforge/HexforgeConfigVersion.cmake" "$libdir/libhexforge_kernel.so"; do
  [ -e "$f" ] || { echo "missing from the installed SDK: $f"; exit 1; }
done

step "configure $example against it"
args=(-S "$example" -B "$work/build" -DCMAKE_PREFIX_PATH="$sdk" -DCMAKE_INSTALL_PREFIX="$plugin_prefix"
      -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=Release)
[ -n "$launcher" ] && args+=(-DCMAKE_CXX_COMPILER_LAUNCHER="$launcher")
# No other Hexforge may satisfy find_package: only the scratch prefix.
cmake "${args[@]}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF \
  >"$work/configure.log" || { cat "$work/configure.log"; exit 1; }

step "build and install the plugin"
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; exit 1; }
if grep -q "warning:" "$work/build.log"; then cat "$work/build.log"; echo "the example builds with warnings"; exit 1; fi
built="$work/build/lib/hexforge/plugins/hexforge-plugin-acme.so"
[ -f "$built" ] || { echo "hexforge_add_plugin did not produce $built"; exit 1; }
cmake --install "$work/build" >/dev/null
installed="$plugin_prefix/${libdir#"$sdk/"}/hexforge/plugins/hexforge-plugin-acme.so"
[ -f "$installed" ] || { echo "the plugin was not installed to $installed"; exit 1; }
plugin_dir="$(dirname "$installed")"

step "load it through HEXFORGE_PLUGIN_PATH"
HEXFORGE_PLUGIN_PATH="$plugin_dir" "$smoke"

# Once the installed CLI lists plugins, it must list this one too.
if [ -x "$sdk/bin/hexforge" ] && "$sdk/bin/hexforge" plugins --help >/dev/null 2>&1; then
  step "hexforge plugins (installed CLI)"
  out="$(HEXFORGE_PLUGIN_PATH="$plugin_dir" "$sdk/bin/hexforge" plugins)"
  echo "$out"
  grep -q "acme@1.0.0" <<<"$out" || { echo "the installed hexforge does not list acme@1.0.0"; exit 1; }
fi
echo "out-of-tree plugin: OK"
