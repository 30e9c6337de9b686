#!/usr/bin/env bash
# quality_study.sh OUT_DIR: does the load capacity (grasp/load_capacity.hpp, `ranking: holding`)
# predict the shake? Plans the SAH (fingertips, links), the Allegro (fingertips) and the Barrett
# (links) on the shipped mug and horse, glmark2's cat and two asteroids, and a capsule made here
# (640 chords x 8 rolls, min_epsilon 0.01, the job keys' defaults), shakes EVERY written grasp
# (shake: {enabled: true, candidates: 0, keep: false}), then computes each grasp's load capacity
# under the variants of build/bin/bench_load_capacity (TSV per list) and prints, via
# scripts/quality_study.py, the within-object Spearman rank correlation of each variant and of the
# robust score with survival, and the rejection threshold that keeps 98 % of the holding grasps.
# One thread, resumes job by job (a list already there is kept). Not part of the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=${1:?usage: quality_study.sh OUT_DIR}
bin=${GRASPGEN_BIN:-build/bin/graspgen}
lc=${GRASPGEN_LOAD_CAPACITY_BIN:-build/bin/bench_load_capacity}
mkdir -p "$out/objects"
export GRASPGEN_CACHE=${GRASPGEN_CACHE:-$out/cache}
. scripts/bench_objects.sh  # the working folder is the repository
glmark2_objects "$out/objects"
$bin make-object capsule "$out/objects/capsule.obj" --radius 0.025 --height 0.09 > /dev/null
printf 'mesh: capsule.obj\nscale: 1.0\n' > "$out/objects/capsule.yaml"
objects=("mug:$src/objects/mug.yaml" "horse:$src/objects/horse.yaml")
for o in cat asteroid_low asteroid_high capsule; do objects+=("$o:$out/objects/$o.yaml"); done
cases=${QUALITY_STUDY_CASES:-"sah:fingertips sah:links allegro:fingertips barrett:links"}
TIMEFORMAT='%U %S'
for c in $cases; do
  hand=${c%%:*}; contacts=${c#*:}
  for e in "${objects[@]}"; do
    name=${e%%:*}; obj=${e#*:}
    d="$out/${hand}_${contacts}/$name"; mkdir -p "$d"
    if [ ! -s "$d/$name.csv" ]; then
      printf 'hand: %s\nobject: %s\ncontacts: %s\nranking: holding\nseed: 1\nthreads: 1\noutput: {dir: %s, name: %s, scenes: 0}\nshake: {enabled: true, candidates: 0, keep: false}\n' \
        "$src/hands/$hand/hand.yaml" "$obj" "$contacts" "$d" "$name" > "$d/job.yaml"
      t=$( { time "$bin" "$d/job.yaml" --quiet > /dev/null 2> "$d/stderr.txt"; } 2>&1 ) || { echo "$hand $contacts $name: graspgen failed" >&2; continue; }
      echo "$t" > "$d/cpu.txt"
    fi
    [ -s "$d/$name.lc.tsv" ] || "$lc" "$d/$name.yaml" > "$d/$name.lc.tsv" 2> "$d/lc_cpu.txt"
    echo "$hand $contacts $name: $(grep -c '^  - rank:' "$d/$name.yaml" || true) grasps, job CPU $(awk '{print $1 + $2}' "$d/cpu.txt") s; $(cat "$d/lc_cpu.txt" | sed 's/.*: //')"
  done
done
python3 "$src/scripts/quality_study.py" "$out"
