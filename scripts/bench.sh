#!/usr/bin/env bash
# Builds and runs the benchmarks; prints their figures. Not part of the test suite.
#   scripts/bench.sh            all: graspgen on horse + bunny, object model, finger IK, arm IK
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release >/dev/null
echo "== machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
echo "== graspgen, horse (paper headline)"; build/bin/bench_graspgen config/bench_horse.yaml
echo "== graspgen, bunny"; build/bin/bench_graspgen config/bench_bunny.yaml
for b in bench_object_model bench_finger_ik bench_workspace bench_force_closure bench_arm_ik; do
  if [ -x build/bin/$b ]; then echo "== $b"; build/bin/$b; fi
done
