#!/usr/bin/env bash
# hold_eval.sh OUT_DIR [HAND] [CONTACTS] [EXTRA_JOB_LINE...]: the default job (surface frames, 640
# chords x 8 rolls) of HAND (default sah) with CONTACTS (default fingertips), with the default job's keys, on the shipped mug
# and on seven objects never used to tune the ranking or the shake (glmark2's cat, two asteroids
# and cube, a box, a cylinder and a capsule of odd sizes made here), then `graspgen shake` of each
# list's top 50 (0.2 kg, the list's friction). Prints per object the grasps written, the top-50
# survival and the CPU seconds (user + sys, one thread) of planning and of shaking. Extra
# arguments are appended to every job as YAML lines (e.g. 'ranking: paper'). Not part of the tests.
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=${1:?usage: hold_eval.sh OUT_DIR [HAND] [CONTACTS] [JOB_LINE...]}; hand=${2:-sah}; contacts=${3:-fingertips}
shift $(( $# < 3 ? $# : 3 ))
bin=${GRASPGEN_BIN:-build/bin/graspgen}
mkdir -p "$out/objects"
export GRASPGEN_CACHE=${GRASPGEN_CACHE:-$out/cache}
m=/usr/share/glmark2/models
. scripts/bench_objects.sh  # the working folder is the repository
glmark2_objects "$out/objects"
printf 'mesh: %s\ntarget_size: 0.065\n' "$m/cube.3ds" > "$out/objects/cube.yaml"
$bin make-object box "$out/objects/box.obj" --size 0.047 0.061 0.093 > /dev/null
$bin make-object cylinder "$out/objects/cyl.obj" --radius 0.029 --height 0.113 > /dev/null
$bin make-object capsule "$out/objects/capsule.obj" --radius 0.023 --height 0.071 > /dev/null
for p in box cyl capsule; do printf 'mesh: %s.obj\nscale: 1.0\n' "$p" > "$out/objects/odd_$p.yaml"; done
objects=("mug:$src/objects/mug.yaml")
for o in cat asteroid_low asteroid_high cube odd_box odd_cyl odd_capsule; do objects+=("$o:$out/objects/$o.yaml"); done
TIMEFORMAT='%U %S'
# the hand's workspace once, into the cache, so that no plan_s below includes building it
"$bin" hand-info "$src/hands/$hand/hand.yaml" > /dev/null 2>&1 || true
printf '%-14s %6s %6s %8s %8s %8s\n' object grasps top50 hold% plan_s shake_s
for e in "${objects[@]}"; do
  name=${e%%:*}; obj=${e#*:}
  d="$out/${hand}_${contacts}/$name"; mkdir -p "$d"
  { printf 'hand: %s\nobject: %s\ncontacts: %s\nseed: 1\nthreads: 1\noutput: {dir: %s, name: %s, scenes: 0}\n' \
      "$src/hands/$hand/hand.yaml" "$obj" "$contacts" "$d" "$name"; for l in "$@"; do echo "$l"; done; } > "$d/job.yaml"
  tp=$( { time "$bin" "$d/job.yaml" --quiet > /dev/null 2>&1; } 2>&1 ) || { echo "$name: graspgen failed"; continue; }
  n=$(grep -c '^  - rank:' "$d/$name.yaml" || true)
  ts=$( { time "$bin" shake "$d/$name.yaml" --out "$d/$name.top50.yaml" --first 50 --threads 1 --quiet > /dev/null 2>&1; } 2>&1 ) || { echo "$name: shake failed"; continue; }
  col=$(head -1 "$d/$name.top50.csv" | tr ',' '\n' | grep -n '^shake_pass$' | cut -d: -f1 || true)
  read -r k h < <(awk -F, -v c="${col:-0}" 'NR > 1 && NR <= 51 {k++; h += (c ? $c : 0)} END {print k + 0, h + 0}' "$d/$name.top50.csv")
  printf '%-14s %6s %6s %7.0f%% %8.2f %8.2f\n' "$name" "$n" "$k" "$(awk -v h="$h" -v k="$k" 'BEGIN {print k ? 100 * h / k : 0}')" \
    "$(echo "$tp" | awk '{print $1 + $2}')" "$(echo "$ts" | awk '{print $1 + $2}')"
done
exit
}
