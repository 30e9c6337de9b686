#!/usr/bin/env bash
# bench_motion.sh [RUNS]: the CPU the motion stage adds (issue 22's target: <= 30 %). The same job
# (a shipped hand on a shipped object, surface frames, seed 1, 1 thread, no shake) with
# motion.plan false and true, CPU seconds of the whole process (user + sys from /usr/bin/time), the
# minimum of RUNS runs (default 3) with the workspace-sphere cache warm; per pair the grasps with
# and without a way in and the extra CPU in percent. Not a test.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
bin=build/bin/graspgen
[ -x "$bin" ] || { echo "$0: build first (bash scripts/build.sh release graspgen)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# hand contacts object: the three kinds of contacts on two objects each
cases="sah:fingertips:mug sah:fingertips:cylinder barrett:links:mug barrett:links:cylinder franka_hand:pads:mug franka_hand:pads:cylinder"
cpu() {  # job -> least CPU s over the runs
  local best=
  for _ in $(seq "$runs"); do
    /usr/bin/time -f '%U %S' -o "$tmp/t" "$bin" "$1" --quiet >/dev/null
    local t
    t=$(awk '{printf "%.3f", $1 + $2}' "$tmp/t")
    best=$(awk -v a="${best:-$t}" -v b="$t" 'BEGIN {print (b < a) ? b : a}')
  done
  echo "$best"
}
field() { grep -o "\"$2\": [0-9]*" "$1" | head -1 | grep -o '[0-9]*$'; }
printf '%-12s %-10s %-9s %9s %9s %7s %8s %8s\n' hand contacts object "off CPU s" "on CPU s" "extra" "way in" "no way"
for c in $cases; do
  IFS=: read -r hand contacts obj <<<"$c"
  for plan in false true; do
    printf 'hand: %s\nobject: %s\ncontacts: %s\nsurface_points: 200\nseed: 1\nthreads: 1\nmotion: {plan: %s}\noutput: {dir: %s, name: %s, scenes: 0}\n' \
      "$PWD/hands/$hand/hand.yaml" "$PWD/objects/$obj.yaml" "$contacts" "$plan" "$tmp/out" "$plan" > "$tmp/$plan.yaml"
  done
  "$bin" "$tmp/false.yaml" --quiet >/dev/null  # warms the workspace-sphere cache
  off=$(cpu "$tmp/false.yaml")
  on=$(cpu "$tmp/true.yaml")
  printf '%-12s %-10s %-9s %9s %9s %6.1f%% %8s %8s\n' "$hand" "$contacts" "$obj" "$off" "$on" \
    "$(awk -v a="$off" -v b="$on" 'BEGIN {print 100 * (b - a) / a}')" \
    "$(field "$tmp/out/true.summary.json" force_closure)" "$(field "$tmp/out/true.summary.json" no_way_in)"
done
echo "load $(cut -d' ' -f1 /proc/loadavg)"
