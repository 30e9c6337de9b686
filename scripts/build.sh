#!/usr/bin/env bash
# build.sh [release|sanitize|tsan] [TARGET...]: configures and builds (everything, or the targets)
# into build/, build-sanitize/ or build-tsan/.
set -euo pipefail
cd "$(dirname "$0")/.."
kind=${1:-release}
case "$kind" in
  release) dir=build; flags=(-DCMAKE_BUILD_TYPE=Release) ;;
  # -O1 -g1: line numbers in sanitizer reports at half the compile time of -O2 -g
  sanitize) dir=build-sanitize; flags=(-DCMAKE_BUILD_TYPE=Sanitize "-DCMAKE_CXX_FLAGS_SANITIZE=-O1 -g1" -DGRASPGEN_SANITIZE=ON -DGRASPGEN_BENCH=OFF) ;;
  # ThreadSanitizer: the planner and selector tests (scripts/test.sh)
  tsan) dir=build-tsan; flags=(-DCMAKE_BUILD_TYPE=Tsan "-DCMAKE_CXX_FLAGS_TSAN=-O1 -g1" -DGRASPGEN_TSAN=ON -DGRASPGEN_BENCH=OFF) ;;
  *) echo "usage: build.sh [release|sanitize|tsan]" >&2; exit 2 ;;
esac
cmake -S . -B "$dir" "${flags[@]}" >/dev/null
shift || true
if [ $# -gt 0 ]; then
  cmake --build "$dir" -j "$(nproc)" --target "$@"
else
  cmake --build "$dir" -j "$(nproc)"
fi
