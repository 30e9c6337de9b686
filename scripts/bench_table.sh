#!/usr/bin/env bash
# bench_table.sh [CONTACTS...]: every shipped hand x every shipped object, plus four meshes never
# used in development (glmark2's cat and two asteroids, a capsule made here), with the default
# job (surface frames, 640 chords x 8 rolls, one thread) for each contact model (default:
# fingertips links). Prints one row per run: frames, grasps, distinct at 10 mm / 10 deg, CPU
# seconds of the whole process (user + sys), grasps per CPU second, median epsilon, and how many
# grasps `graspgen verify` passes. Not part of the test suite.
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
contacts=("$@")
[ ${#contacts[@]} -gt 0 ] || contacts=(fingertips links)
bin=build/bin/graspgen
[ -x "$bin" ] || { bash scripts/setup.sh; bash scripts/build.sh release graspgen >/dev/null; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# the unseen objects
. scripts/bench_objects.sh  # the working folder is the repository
glmark2_objects "$tmp"
"$bin" make-object capsule "$tmp/capsule.obj" --radius 0.025 --height 0.09 >/dev/null
printf 'mesh: capsule.obj\nscale: 1.0\n' > "$tmp/capsule.yaml"
objects=()
for o in objects/*.yaml; do objects+=("$src/$o"); done
objects+=("$tmp/cat.yaml" "$tmp/asteroid_low.yaml" "$tmp/asteroid_high.yaml" "$tmp/capsule.yaml")
echo "== machine: $(nproc) cores,$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2)"
printf '%-10s %-9s %-14s %6s %6s %8s %7s %8s %9s %9s\n' contacts hand object frames grasps distinct cpu_s per_cpu_s median_eps verified
for c in "${contacts[@]}"; do
  for h in hands/*/hand.yaml; do
    hand=$(basename "$(dirname "$h")")
    for o in "${objects[@]}"; do
      name=$(basename "$o" .yaml)
      job="$tmp/${c}_${hand}_$name.yaml"
      printf 'hand: %s\nobject: %s\ncontacts: %s\nseed: 1\nthreads: 1\noutput: {dir: %s, name: %s, scenes: 0}\n' \
        "$src/$h" "$o" "$c" "$tmp/out" "${c}_${hand}_$name" > "$job"
      # warm the workspace-sphere cache so that its one-off cost is not counted
      "$bin" hand-info "$h" >/dev/null 2>&1 || true
      TIMEFORMAT='%U %S'
      t=$( { time "$bin" "$job" --quiet >/dev/null 2>&1; } 2>&1 ) || { echo "$c $hand $name: graspgen failed"; continue; }
      cpu=$(echo "$t" | awk '{printf "%.2f", $1 + $2}')
      s="$tmp/out/${c}_${hand}_$name.summary.json"
      frames=$(grep -o '"frames": [0-9][0-9]*' "$s" | head -1 | grep -o '[0-9]*$')
      grasps=$(grep -o '"written": [0-9]*' "$s" | grep -o '[0-9]*$')
      distinct=$(grep -o '"within_10mm_10deg": [0-9]*' "$s" | grep -o '[0-9]*$')
      eps=$(awk -F, 'NR > 1 {print $12}' "$tmp/out/${c}_${hand}_$name.csv" | sort -g | awk '{a[NR] = $1} END {if (NR) print a[int((NR + 1) / 2)]; else print 0}')
      ver=$("$bin" verify "$tmp/out/${c}_${hand}_$name.yaml" --quiet 2>&1 | grep -o '[0-9]* of [0-9]* grasps pass' || echo "verify failed")
      rate=$(awk -v g="$grasps" -v t="$cpu" 'BEGIN {printf "%.1f", (t > 0 ? g / t : 0)}')
      printf '%-10s %-9s %-14s %6s %6s %8s %7s %8s %9.4f %9s\n' "$c" "$hand" "$name" "$frames" "$grasps" "$distinct" "$cpu" "$rate" "$eps" "${ver%% grasps pass}"
    done
  done
done
exit
}
