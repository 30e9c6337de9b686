#!/usr/bin/env bash
# run.sh DEST: the real-hands table. DEST is the folder extract.sh filled (DEST/src/PKG packages,
# DEST/HAND/HAND.urdf). For each hand: its hand.yaml (this folder's HAND/hand.yaml, copied beside
# the URDF; package:// through ROS_PACKAGE_PATH=DEST/src, as a ROS user has it), the lines it
# differs from `graspgen hand-init`'s starter (HAND/init.yaml, the hand-init output kept for the
# count), `hand-info`, then the default job (surface frames, seed 1, one thread) on the mug and
# four meshes nobody tuned on, with contacts fingertips and links, `verify` and `shake` of each list.
# Prints one row per run: force-closure grasps, written, verify, shaken and held, CPU s of the
# job and of the shake (user + sys), exit codes. Logs and lists in DEST/out/ (or $OUT).
# Environment: HANDS, OBJECTS, MODES (space-separated subsets; MODES default: pads for the grippers,
# fingertips and links for the others), SHAKE_FIRST (grasps shaken per
# list, default 100; 0 = all), GRASPGEN (default: build/bin/graspgen of this checkout), JOB_EXTRA
# (lines added to every job, e.g. the dense mode: $'target_grasps: 50\nshake: {enabled: true,
# candidates: 0, keep: true}'; its lists hold only grasps that held, and the shake re-checks them).
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -uo pipefail
[ $# -eq 1 ] || { sed -n 2,14p "$0" >&2; exit 2; }
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
dest=$(cd "$1" && pwd)
G=${GRASPGEN:-$repo/build/bin/graspgen}
[ -x "$G" ] || { echo "run.sh: no $G (bash scripts/build.sh release graspgen)" >&2; exit 2; }
hands=${HANDS:-shadow allegro leap franka robotiq}
objects=${OBJECTS:-mug cat asteroid_low asteroid_high capsule}
# the contact modes of a hand: a parallel gripper's pads, a multi-fingered hand's fingertips and links
modesOf() { if [ -n "${MODES:-}" ]; then echo "$MODES"; else case $1 in franka|robotiq) echo pads ;; *) echo fingertips links ;; esac; fi; }
first=${SHAKE_FIRST:-100}
export ROS_PACKAGE_PATH=$dest/src GRASPGEN_CACHE=$dest/cache
out=${OUT:-$dest/out}
mkdir -p "$out/objects"

# the objects: the shipped mug, and glmark2's cat and asteroids and a capsule (as scripts/bench_table.sh)
cp "$repo/objects/mug.yaml" "$repo/objects/mug.obj" "$out/objects/"
. "$repo/scripts/bench_objects.sh"
glmark2_objects "$out/objects"
"$G" make-object capsule "$out/objects/capsule.obj" --radius 0.025 --height 0.09 >/dev/null
printf 'mesh: capsule.obj\nscale: 1.0\n' > "$out/objects/capsule.yaml"

cpu() { awk '{printf "%.1f", $1 + $2}' "$1" 2>/dev/null || echo -; }
json() { grep -o "\"$2\": [0-9]*" "$1" 2>/dev/null | head -1 | grep -o '[0-9]*$' || echo -; }

echo "== graspgen $(git -C "$repo" rev-parse --short HEAD), $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
for h in $hands; do
  cp "$here/$h/hand.yaml" "$dest/$h/hand.yaml"
  edited=$(python3 - "$here/$h/init.yaml" "$here/$h/hand.yaml" <<'EOF'
import difflib, sys
a, b = (open(p).read().splitlines() for p in sys.argv[1:])
n = 0
for tag, i1, i2, j1, j2 in difflib.SequenceMatcher(None, a, b).get_opcodes():
    if tag != "equal":
        n += max(i2 - i1, j2 - j1)
print(n)
EOF
)
  ( cd "$dest/$h" && /usr/bin/time -f '%U %S' -o "$out/$h.info.time" "$G" hand-info hand.yaml > "$out/$h.info.txt" 2>&1 )
  rc=$?
  always=$(grep -c 'collide in \([0-9]*\) of \1\b' "$out/$h.info.txt")
  echo "== $h: $edited lines edited from hand-init's; hand-info exit $rc, $(cpu "$out/$h.info.time") CPU s, $(grep -c 'collide in' "$out/$h.info.txt") link pairs collide somewhere, $always in every sample"
  grep '^note\|^warning' "$out/$h.info.txt" | sort -u | sed 's/^/   /'
done
printf '%-8s %-10s %-13s %4s %6s %7s %6s %-14s %6s %5s %6s %6s\n' hand contacts object exit fc written job_s verify shaken held shake_s message
for h in $hands; do
  for c in $(modesOf "$h"); do
    for o in $objects; do
      name=${h}_${c}_$o
      job=$out/$name.job.yaml
      printf 'hand: %s\nobject: %s\ncontacts: %s\nseed: 1\nthreads: 1\noutput: {dir: %s, name: %s, scenes: 0}\n' \
        "$dest/$h/hand.yaml" "$out/objects/$o.yaml" "$c" "$out" "$name" > "$job"
      [ -z "${JOB_EXTRA:-}" ] || printf '%s\n' "$JOB_EXTRA" >> "$job"
      /usr/bin/time -f '%U %S' -o "$out/$name.time" "$G" "$job" > "$out/$name.log" 2>&1
      rc=$?
      s=$out/$name.summary.json
      fc=$(json "$s" force_closure); wr=$(json "$s" written)
      ver=- shaken=- held=- st=- msg=
      [ $rc -eq 0 ] || msg=$(grep -m1 -i 'error' "$out/$name.log" | cut -c1-150)
      if [ $rc -eq 0 ] && [ "$wr" != - ] && [ "$wr" -gt 0 ]; then
        ver=$("$G" verify "$out/$name.yaml" --quiet 2>&1 | grep -o '[0-9]* of [0-9]*' | head -1 | tr -d ' ' | sed 's/of/\//')
        [ -n "$ver" ] || ver=failed
        /usr/bin/time -f '%U %S' -o "$out/$name.shake.time" "$G" shake "$out/$name.yaml" --first "$first" --threads 1 --quiet \
          --out "$out/$name.shaken.yaml" > "$out/$name.shake.log" 2>&1
        shaken=$(json "$out/$name.shaken.shake.json" shaken); held=$(json "$out/$name.shaken.shake.json" passed)
        st=$(cpu "$out/$name.shake.time")
      elif [ $rc -eq 0 ]; then
        msg=$(grep -m1 'no grasp' "$out/$name.log" | sed 's/^graspgen: //' | cut -c1-150)
      fi
      printf '%-8s %-10s %-13s %4s %6s %7s %6s %-14s %6s %5s %6s  %s\n' "$h" "$c" "$o" "$rc" "$fc" "$wr" "$(cpu "$out/$name.time")" \
        "$ver" "$shaken" "$held" "$st" "$msg"
    done
  done
done
exit
}
