#!/usr/bin/env bash
# bench_motion_cpu.sh OUT_DIR: issue 22's cost of the motion stage. One hand set-up (HAND, default
# barrett; CONTACTS, default links) on glmark2's asteroids and cat, a capsule made here and two of
# scripts/unseen_objects.py's meshes (bottle, ring): the default job (surface frames, seed 1, one
# thread, the shake off), once with `motion: {plan: true}` and once with false (the run before
# issue 22), back to back. Prints per object the CPU seconds of each whole process (user + sys),
# the grasps each wrote and the extra of the planned run in %. The workspace spheres are built
# into the cache before the first run, and the first object's planned job is run once before the
# table (neither counted: the first timed run of a fresh binary cost 0.2 CPU s more, the SAH's
# asteroid-low +35 % instead of +16 %). Not part of the tests; run it on a quiet machine.
# Env: OBJECTS (names), GRASPGEN (binary), HAND, CONTACTS.
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=${1:?usage: bench_motion_cpu.sh OUT_DIR}
bin=${GRASPGEN:-$src/build/bin/graspgen}
[ -x "$bin" ] || { echo "$0: no $bin (build first: bash scripts/build.sh release)" >&2; exit 2; }
hand=${HAND:-barrett}
contacts=${CONTACTS:-links}
mkdir -p "$out/objects"
export GRASPGEN_CACHE=${GRASPGEN_CACHE:-$out/cache}
. scripts/bench_objects.sh  # the working folder is the repository
table_objects "$out/objects" "$bin"
"$bin" hand-info "$src/hands/$hand/hand.yaml" > /dev/null  # the workspace spheres, into the cache
read -r -a objects <<< "${OBJECTS:-asteroid_low capsule bottle cat ring asteroid_high}"
job() {  # job DIR PLAN OBJECT: the job file of one run
  mkdir -p "$1"
  printf '%s\n' "hand: $src/hands/$hand/hand.yaml" "object: $out/objects/$3.yaml" "contacts: $contacts" "seed: 1" \
    "threads: 1" "shake: {enabled: false}" "motion: {plan: $2}" "output: {dir: $1, name: l, scenes: 0}" > "$1/job.yaml"
}
job "$out/warm-up" true "${objects[0]}"
"$bin" "$out/warm-up/job.yaml" > "$out/warm-up/log" 2>&1 || { cat "$out/warm-up/log" >&2; exit 1; }
echo "== graspgen $(git rev-parse --short HEAD), $hand $contacts, $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
printf '%-14s %9s %8s %10s %9s %7s\n' object plan_cpu written nplan_cpu written extra
for o in "${objects[@]}"; do
  declare -A cpu=() written=()
  for p in true false; do
    d=$out/$o.$p
    job "$d" "$p" "$o"
    /usr/bin/time -f '%U %S' -o "$d/time" "$bin" "$d/job.yaml" > "$d/log" 2>&1 || { cat "$d/log" >&2; exit 1; }
    cpu[$p]=$(awk '{printf "%.2f", $1 + $2}' "$d/time")
    written[$p]=$(grep -o '"written": [0-9]*' "$d/l.summary.json" | head -1 | grep -o '[0-9]*$')
  done
  extra=$(awk -v a="${cpu[true]}" -v b="${cpu[false]}" 'BEGIN {printf "%+.0f%%", 100 * (a - b) / b}')
  printf '%-14s %9s %8s %10s %9s %7s\n' "$o" "${cpu[true]}" "${written[true]}" "${cpu[false]}" "${written[false]}" "$extra"
done
exit
}
