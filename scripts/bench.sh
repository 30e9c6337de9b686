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
# yield sensitivity on the horse to the sharp-edge filter (the paper's 26 mm removes most
# contacts on this low-poly mesh) and to the original LAAS code's 70 deg force-ellipsoid angle
echo "== horse yield sensitivity (1 thread)"
tmp=$(mktemp -d)
for v in "sharp_edge_distance: 0.013" "sharp_edge_distance: 0.0065" "sharp_edge_distance: 0.0" \
         "sharp_edge_distance: 0.013|force_ellipsoid_angle_deg: 70"; do
  sed -e "s|\.\./|$PWD/|" -e '/^force_ellipsoid_angle_deg/d' config/bench_horse.yaml > "$tmp/job.yaml"
  case "$v" in *force_ellipsoid*) ;; *) echo "force_ellipsoid_angle_deg: 60" >> "$tmp/job.yaml" ;; esac
  echo "$v" | tr '|' '\n' >> "$tmp/job.yaml"
  build/bin/graspgen "$tmp/job.yaml" --out "$tmp/out" --threads 1 --quiet > /dev/null
  echo "  $v: $(grep -o '"force_closure": [0-9]*' "$tmp/out/horse_sah.summary.json")"
done
rm -rf "$tmp"
# the shake test: 50 grasps of the SAH on the mug and on the sphere, one thread
echo "== graspgen shake, 50 grasps, 1 thread"
tmp=$(mktemp -d)
for o in mug sphere; do
  printf '%s\n' "hand: $PWD/hands/sah/hand.yaml" "object: $PWD/objects/$o.yaml" "frames: grid" "positions: 64" "orientations: 72" \
    "min_epsilon: 0" "max_grasps: 50" "threads: 0" "output: {dir: $tmp/$o, name: $o, scenes: 0}" > "$tmp/$o.yaml"
  build/bin/graspgen "$tmp/$o.yaml" --quiet > /dev/null
  build/bin/graspgen shake "$tmp/$o/$o.yaml" --threads 1 --quiet > "$tmp/$o.out"
  echo "  $o: $(head -1 "$tmp/$o.out" | sed 's/.*: //'), $(grep -o '"seconds": [0-9.]*' "$tmp/$o/$o.shaken.shake.json") (object load excluded)"
  # CPU per grasp, from the grasp against replaying a motion made by the bench (both presets)
  build/bin/bench_shake_replay "$tmp/$o/$o.yaml" 20 | sed 's/^/  /'
done
rm -rf "$tmp"
