#!/usr/bin/env bash
# shake_agreement.sh OUT_DIR [PAIRS...]: the shake's fast protocol against the full one (issue 23).
# Plans the default job's surface lists (640 chords x 8 rolls, min_epsilon 0.01, planned motions,
# no shake) of hand/object pairs, then shakes every grasp of each list twice with one thread:
# the full protocol (every trial in the fixed order +x -x +y -y +z -z, each in a fresh Bullet world
# from the squeeze) and `--fast` (shake.fast). Prints per pair the grasps, the verdicts that agree,
# the holding count of each, and the CPU s per grasp (user + sys / grasps) of each, then the totals.
# PAIR = HAND:CONTACTS:OBJECT with OBJECT one of mug cat asteroid_low asteroid_high odd_capsule
# (default: the six pairs below). Lists are reused when OUT_DIR already holds them. Not a test.
{  # the whole script is read before it runs: editing it during a long run cannot change that run
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
out=${1:?usage: shake_agreement.sh OUT_DIR [HAND:CONTACTS:OBJECT...]}
shift
bin=${GRASPGEN_BIN:-$src/build/bin/graspgen}
pairs=("$@")
[ ${#pairs[@]} -gt 0 ] || pairs=(sah:fingertips:mug sah:fingertips:cat sah:fingertips:asteroid_low
  allegro:fingertips:mug allegro:fingertips:cat sah:links:mug)
mkdir -p "$out/objects"
export GRASPGEN_CACHE=${GRASPGEN_CACHE:-$out/cache}
. scripts/bench_objects.sh  # the working folder is the repository
glmark2_objects "$out/objects"
"$bin" make-object capsule "$out/objects/capsule.obj" --radius 0.023 --height 0.071 > /dev/null
printf 'mesh: capsule.obj\nscale: 1.0\n' > "$out/objects/odd_capsule.yaml"
cp "$src/objects/mug.yaml" "$out/objects/mug.yaml"
sed -i "s#^mesh: *#mesh: $src/objects/#" "$out/objects/mug.yaml"
cpu() { awk '{print $1 + $2}' "$1"; }
# verdicts of a shaken list's CSV, one per line in list order
verdicts() { awk -F, 'NR == 1 {for (i = 1; i <= NF; i++) if ($i == "shake_pass") c = i; next} {print $c}' "$1"; }
printf '%-30s %6s %7s %6s %6s %9s %9s %6s\n' pair grasps agree% held_f held_q full_s/g fast_s/g ratio
tn=0; ta=0; tf=0; tq=0
for p in "${pairs[@]}"; do
  IFS=: read -r hand contacts obj <<< "$p"
  d="$out/${hand}_${contacts}_$obj"; mkdir -p "$d"
  if [ ! -s "$d/list.yaml" ]; then
    printf 'hand: %s\nobject: %s\ncontacts: %s\nseed: 1\nthreads: 1\nshake: {enabled: false}\noutput: {dir: %s, name: list, scenes: 0}\n' \
      "$src/hands/$hand/hand.yaml" "$out/objects/$obj.yaml" "$contacts" "$d" > "$d/job.yaml"
    "$bin" "$d/job.yaml" --quiet > /dev/null
  fi
  n=$(grep -c '^  - rank:' "$d/list.yaml" || true)
  [ "$n" -gt 0 ] || { printf '%-30s %6s\n' "$p" 0; continue; }
  for proto in full fast; do
    /usr/bin/time -f '%U %S' -o "$d/$proto.time" "$bin" shake "$d/list.yaml" --out "$d/$proto.yaml" --threads 1 \
      $([ "$proto" = fast ] && echo --fast) --quiet > /dev/null
  done
  a=$(paste -d' ' <(verdicts "$d/full.csv") <(verdicts "$d/fast.csv") | awk '$1 == $2' | wc -l)
  hf=$(verdicts "$d/full.csv" | grep -c '^1$' || true); hq=$(verdicts "$d/fast.csv" | grep -c '^1$' || true)
  f=$(cpu "$d/full.time"); q=$(cpu "$d/fast.time")
  awk -v p="$p" -v n="$n" -v a="$a" -v hf="$hf" -v hq="$hq" -v f="$f" -v q="$q" \
    'BEGIN {printf "%-30s %6d %6.1f%% %6d %6d %9.4f %9.4f %6.2f\n", p, n, 100 * a / n, hf, hq, f / n, q / n, q / f}'
  tn=$((tn + n)); ta=$((ta + a)); tf=$(awk -v x="$tf" -v y="$f" 'BEGIN {print x + y}'); tq=$(awk -v x="$tq" -v y="$q" 'BEGIN {print x + y}')
done
awk -v n="$tn" -v a="$ta" -v f="$tf" -v q="$tq" \
  'BEGIN {if (n) printf "%-30s %6d %6.1f%% %6s %6s %9.4f %9.4f %6.2f\n", "all", n, 100 * a / n, "", "", f / n, q / n, q / f}'
exit
}
