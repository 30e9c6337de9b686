#!/usr/bin/env bash
# Installs what is missing, builds (release and ASan+UBSan) and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs=$(nproc)
bash scripts/build.sh release
(cd build && ctest --output-on-failure -j "$jobs" --timeout 600)
# the sanitizer build runs the unit tests (whole-run CLI tests run in the release build above),
# so it builds just their executables
bash scripts/build.sh sanitize graspgen_tests
(cd build-sanitize && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
   ctest --output-on-failure -j "$jobs" --timeout 900 -LE cli)
