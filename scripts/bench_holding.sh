#!/usr/bin/env bash
# bench_holding.sh OUT_DIR [JOB_LINE...]: issue 23's table. Four hand set-ups (SAH fingertips, SAH
# links, Allegro fingertips, Barrett links) x six objects (the shipped mug and horse, glmark2's
# cat and two asteroids, a capsule made here) plus the six meshes of scripts/unseen_objects.py
# (spool, mushroom, handle, fandisk-like part, bottle, ring), each a default job (surface frames,
# 640 chords x 8 rolls, seed 1, one thread) with the shake on and only the grasps that hold
# written (`shake: {enabled: true, keep: true}`; SHAKE_CANDIDATES=N shakes the best N, default 100
# as the default job; 0 = every candidate). Extra arguments are appended to every job as YAML
# lines (e.g. 'ranking: holding'). Prints per job: force-closure grasps, shaken, held (= written),
# distinct at 10 mm / 10 deg, CPU seconds of the whole process (user + sys) and held per CPU
# second; then the totals of the 4 x 6 table, of the unseen meshes and of both. The workspace
# spheres are built into the cache before any job (not counted). Not part of the tests.
# Env: HANDS (e.g. "sah:fingertips barrett:links"), OBJECTS (names), GRASPGEN (binary), SHAKE_KEYS
# (more keys of the shake map, e.g. "fast: true"), REPLAY=N: the independent MuJoCo replay
# (build/bin/mujoco_replay, shares no code with graspgen) of each list's first N written grasps
# from their own pre-grasp, approach and squeeze; adds the columns replayed and replay_held and a
# total (issue 22's >= 85 %); REPLAY_ARGS: more options of the replay (e.g. --multiccd).
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=${1:?usage: bench_holding.sh OUT_DIR [JOB_LINE...]}
shift
bin=${GRASPGEN:-$src/build/bin/graspgen}
[ -x "$bin" ] || { echo "$0: no $bin (build first: bash scripts/build.sh release)" >&2; exit 2; }
mkdir -p "$out/objects"
export GRASPGEN_CACHE=${GRASPGEN_CACHE:-$out/cache}
. scripts/bench_objects.sh  # the working folder is the repository
table_objects "$out/objects" "$bin"
declare -A path=([mug]=$src/objects/mug.yaml [horse]=$src/objects/horse.yaml)
for o in cat asteroid_low asteroid_high capsule spool mushroom handle fandisk bottle ring; do path[$o]=$out/objects/$o.yaml; done
table=(mug horse cat asteroid_low asteroid_high capsule)
unseen=(spool mushroom handle fandisk bottle ring)
read -r -a objects <<< "${OBJECTS:-${table[*]} ${unseen[*]}}"
read -r -a setups <<< "${HANDS:-sah:fingertips sah:links allegro:fingertips barrett:links}"
candidates=${SHAKE_CANDIDATES:-100}
for s in "${setups[@]}"; do "$bin" hand-info "$src/hands/${s%%:*}/hand.yaml" > /dev/null 2>&1 || true; done
field() { grep -o "\"$1\": [0-9.]*" "$2" | head -1 | grep -o '[0-9.]*$' || echo 0; }
echo "== $(nproc) cores,$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2); shake candidates $candidates ${SHAKE_KEYS:-}; extra: $*${REPLAY_ARGS:+; replay $REPLAY_ARGS}"
replay=${REPLAY:-0}
replayer=$(dirname "$bin")/mujoco_replay
[ "$replay" = 0 ] || [ -x "$replayer" ] || { echo "$0: REPLAY needs $replayer (bash scripts/build.sh release)" >&2; exit 2; }
printf '%-9s %-10s %-14s %6s %6s %6s %8s %7s %9s %8s %6s\n' hand contacts object fc shaken held distinct cpu_s held/cpu_s replayed r_held
rows=$out/rows.txt
: > "$rows"
for s in "${setups[@]}"; do
  hand=${s%%:*} contacts=${s#*:}
  for o in "${objects[@]}"; do
    name=${hand}_${contacts}_$o d=$out/runs/$name
    mkdir -p "$d"
    { printf 'hand: %s\nobject: %s\ncontacts: %s\nseed: 1\nthreads: 1\n' "$src/hands/$hand/hand.yaml" "${path[$o]}" "$contacts"
      printf 'shake: {enabled: true, candidates: %s, keep: true%s}\noutput: {dir: %s, name: %s, scenes: 0}\n' "$candidates" \
        "${SHAKE_KEYS:+, $SHAKE_KEYS}" "$d" "$name"
      for l in "$@"; do echo "$l"; done; } > "$d/job.yaml"
    if ! /usr/bin/time -f '%U %S' -o "$d/time" "$bin" "$d/job.yaml" --quiet > "$d/log" 2>&1; then
      echo "$name: graspgen failed (see $d/log)"; continue
    fi
    j=$d/$name.summary.json
    cpu=$(awk '{printf "%.2f", $1 + $2}' "$d/time")
    fc=$(field force_closure "$j") sh=$(field shaken "$j") held=$(field written "$j") dist=$(field within_10mm_10deg "$j")
    group=table; [[ " ${unseen[*]} " == *" $o "* ]] && group=unseen
    rn=0 rh=0
    if [ "$replay" != 0 ] && [ "$held" -gt 0 ]; then
      "$replayer" "$d/$name.yaml" --start pregrasp --first "$replay" ${REPLAY_ARGS:-} > "$d/replay" 2>&1 || true
      read -r rh rn < <(sed -nE 's|^held ([0-9]+)/([0-9]+) replayed.*|\1 \2|p' "$d/replay") || true
      rn=${rn:-0} rh=${rh:-0}
    fi
    echo "$group $hand $contacts $o $fc $sh $held $dist $cpu $rn $rh" >> "$rows"
    printf '%-9s %-10s %-14s %6s %6s %6s %8s %7s %9.2f %8s %6s\n' "$hand" "$contacts" "$o" "$fc" "$sh" "$held" "$dist" "$cpu" \
      "$(awk -v h="$held" -v c="$cpu" 'BEGIN {print (c > 0) ? h / c : 0}')" "$rn" "$rh"
  done
done
awk '{n[$1] += $7; c[$1] += $9; n["all"] += $7; c["all"] += $9; if ($7 + 0 == 0) {z[$1]++; z["all"]++}
      r[$1] += $10; h[$1] += $11; r["all"] += $10; h["all"] += $11}
     END {for (g in n) printf "total %-7s held %6d  cpu_s %8.1f  held/cpu_s %6.2f  empty lists %d  replay %d/%d\n", g, n[g], c[g],
                              (c[g] > 0 ? n[g] / c[g] : 0), z[g] + 0, h[g], r[g]}' "$rows" | sort
exit
}
