#!/usr/bin/env bash
# fuzz.sh [SECONDS] [HARNESS...]: builds the libFuzzer harnesses (tests/fuzz/fuzz_*.cpp) with
# clang, ASan and UBSan into build-fuzz/ and runs each for SECONDS (default 60) on a scratch copy
# of its seed corpus (tests/fuzz/corpus/NAME). Fails on a crash, a sanitizer report, an input
# slower than 10 s (a hang) or over 2 GB. A failing input is kept in build-fuzz/artifacts/: add
# it to tests/fuzz/regressions/NAME/ once fixed, so the replay test runs it from then on.
# assimp runs in a child process with a 2 s CPU budget here (GRASPGEN_MESH_CPU_SECONDS): its own
# crashes and hangs are answers (exit 2), not findings; the inputs that caused one are collected
# in build-fuzz/child_failures/ (regression material) and counted in the summary line.
set -euo pipefail
cd "$(dirname "$0")/.."
secs=${1:-60}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(job grasp_list mesh hand part)
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Fuzz "-DCMAKE_CXX_FLAGS_FUZZ=-O1 -g1" \
  -DGRASPGEN_FUZZ=ON -DGRASPGEN_BENCH=OFF >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${harnesses[@]/#/fuzz_}"
mkdir -p build-fuzz/artifacts build-fuzz/child_failures
status=0
for h in "${harnesses[@]}"; do
  work=$(mktemp -d)
  mkdir "$work/corpus" "$work/tmp"
  cp tests/fuzz/corpus/"$h"/* "$work/corpus"/
  echo "fuzz.sh: $h for $secs s (seed corpus $(ls tests/fuzz/corpus/"$h" | wc -l) inputs)" >&2
  if ! TMPDIR="$work/tmp" GRASPGEN_MESH_CPU_SECONDS=2 GRASPGEN_FUZZ_CHILD_FAILURES="$PWD/build-fuzz/child_failures" ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      build-fuzz/tests/fuzz/fuzz_"$h" "$work/corpus" -max_total_time="$secs" -seed=1 -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
      -artifact_prefix=build-fuzz/artifacts/"$h"- -print_final_stats=1 -print_coverage=0 2>build-fuzz/fuzz_"$h".log; then
    echo "fuzz.sh: $h FAILED (log build-fuzz/fuzz_$h.log, input in build-fuzz/artifacts/)" >&2
    tail -40 build-fuzz/fuzz_"$h".log >&2
    status=1
  fi
  execs=$(grep -E "^stat::number_of_executed_units" build-fuzz/fuzz_"$h".log | awk '{print $2}' || true)
  cov=$(grep -oE "cov: [0-9]+ ft: [0-9]+" build-fuzz/fuzz_"$h".log | tail -1 || true)
  child=$(grep -c "^fuzz: assimp" build-fuzz/fuzz_"$h".log || true)
  echo "fuzz.sh: $h: ${execs:-?} executions in $secs s, ${cov:-no coverage line}, corpus $(ls tests/fuzz/corpus/"$h" | wc -l) -> $(ls "$work/corpus" | wc -l) inputs, regressions $(ls tests/fuzz/regressions/"$h" 2>/dev/null | wc -l), assimp child failures contained $child" >&2
  rm -rf "$work"
done
exit $status
