#!/usr/bin/env bash
# The installed package: `cmake --install` into a fresh prefix, then this folder's project is
# configured against it with find_package, built and run.
# usage: run.sh BUILD_DIR SOURCE_DIR [WITH_PYTHON (1: the Python module is built and installed)]
set -uo pipefail
build=$(cd "$1" && pwd); src=$(cd "$2" && pwd); with_python=${3:-0}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
prefix="$tmp/prefix"
t0=$(date +%s.%N)
cmake --install "$build" --prefix "$prefix" > "$tmp/install.log" 2>&1 || fail "install: $(tail -5 "$tmp/install.log")"
for f in bin/graspgen bin/graspselect lib/libgraspgen_grasp.a include/graspgen/io/grasp_list.hpp \
         lib/cmake/graspgen/graspgenConfig.cmake lib/cmake/graspgen/graspgenConfigVersion.cmake \
         share/graspgen/hands/sah/hand.yaml share/graspgen/hands/barrett/hand.yaml share/graspgen/hands/allegro/hand.yaml; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
# private headers stay private (the list: lib/cmake/graspgen_install.cmake); every graspgen
# include of an installed header is installed too (each also compiles alone: headers_alone below)
for h in grasp/planner_data.hpp mesh/object_queries.hpp select/selector.hpp select/robot.hpp; do
  [ -e "$prefix/include/graspgen/$h" ] && fail "a private header is installed: graspgen/$h"
done
n_headers=0
while IFS= read -r h; do
  n_headers=$((n_headers + 1))
  for inc in $(sed -n 's|^#include "\(graspgen/[^"]*\)".*|\1|p' "$h"); do
    [ -e "$prefix/include/$inc" ] || fail "installed ${h#$prefix/include/} includes $inc, which is not installed"
  done
done < <(find "$prefix/include/graspgen" -name '*.hpp' | sort)
[ "$n_headers" -gt 0 ] || fail "no header installed"
echo "installed headers: $n_headers of $(find "$src/lib/graspgen" -name '*.hpp' | wc -l)"
grep -rlF -e "$src/" -e "$build/" "$prefix/lib/cmake" > "$tmp/leaks" && fail "installed CMake files name the source or build tree: $(cat "$tmp/leaks")"
cmake -S "$src/tests/consumer" -B "$tmp/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON -DGRASPGEN_HEADER_DIR="$prefix/include" > "$tmp/configure.log" 2>&1 || fail "configure: $(tail -20 "$tmp/configure.log")"
grep -qF "$src/lib" "$tmp/consumer/compile_commands.json" && fail "the consumer's include paths point into the source tree"
cmake --build "$tmp/consumer" -j 2 > "$tmp/build.log" 2>&1 || fail "build: $(tail -30 "$tmp/build.log")"
t1=$(date +%s.%N)
mkdir -p "$tmp/work"
"$tmp/consumer/consumer" "$tmp/work" || fail "the consumer failed"
# the installed apps run on the installed data
"$prefix/bin/graspgen" hand-info "$prefix/share/graspgen/hands/barrett/hand.yaml" > /dev/null || fail "installed graspgen hand-info"
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "install + consumer configure and build: %.1f s wall\n", b - a }'
# the installed Python module
[ "$with_python" = 1 ] && { PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c "import graspgen, sys; h = graspgen.load_hand(sys.argv[1]); assert h.name == 'sah'" \
  "$prefix/share/graspgen/hands/sah/hand.yaml" || fail "the installed Python module"; }
echo "PASS"
