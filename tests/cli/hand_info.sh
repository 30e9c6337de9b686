#!/usr/bin/env bash
# graspgen hand-info on every shipped hand (exit 0, figures printed, PLY files written) and on a
# broken hand.yaml (exit 2, the message names the file and the key).
# usage: bash hand_info.sh BIN_DIR SOURCE_DIR
set -u
BIN="$1/graspgen"
SRC=$(cd "$2" && pwd)
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

for hand in "$SRC"/hands/*/hand.yaml; do
  name=$(basename "$(dirname "$hand")")
  out="$TMP/$name.txt"
  "$BIN" hand-info "$hand" --ik-targets 300 --spheres-ply "$TMP/$name-spheres.ply" \
      --workspace-ply "$TMP/$name-ws.ply" --cache-dir "$TMP/cache" >"$out" 2>&1 || { cat "$out"; fail "$name: exit $?"; }
  grep -q "^fingers (planning order):" "$out" || fail "$name: no finger list"
  grep -q "auto: .* % solved" "$out" || fail "$name: no IK figures"
  grep -q "coverage .* soundness" "$out" || fail "$name: no coverage/soundness"
  grep -q "grasp centre" "$out" || fail "$name: no grasp centre"
  head -c 3 "$TMP/$name-spheres.ply" | grep -q ply || fail "$name: spheres PLY missing"
  head -c 3 "$TMP/$name-ws.ply" | grep -q ply || fail "$name: workspace PLY missing"
  # a second run loads the cached workspace
  "$BIN" hand-info "$hand" --ik-targets 10 --cache-dir "$TMP/cache" >"$out.2" 2>&1 || fail "$name: second run"
  grep -q "(from cache)" "$out.2" || fail "$name: cache not used"
  # the figures are the same, loaded or computed
  diff <(grep "spheres, radii" "$out") <(grep "spheres, radii" "$out.2") >/dev/null || fail "$name: cached figures differ"
done

# the SAH workspace is sound (>= 99 % of the points inside the spheres are reached by IK)
grep -E "^  (thumb|fore|middle|ring) " "$TMP/sah.txt" | grep "soundness" | while read -r line; do
  s=$(echo "$line" | sed -E 's/.*soundness ([0-9.]+) %.*/\1/')
  awk -v s="$s" 'BEGIN { exit !(s >= 99.0) }' || fail "sah soundness $s: $line"
done || exit 1

# hand-info's workspace defaults are a job's (WorkspaceOptions): the k_max and r_min it printed
# without --k-max/--r-min equal the defaults docs/job-reference.md documents (which
# job_test_job_defaults checks against an empty job, and job_test_job_options against
# WorkspaceOptions{})
used=$(sed -nE 's/^workspace spheres \(Algorithm 1, k_max ([0-9]+), r_min ([0-9.e-]+) m\).*/\1, \2/p' "$TMP/sah.txt")
documented="$(sed -nE 's/^\| k_max \|.*\| ([^|]+) \|$/\1/p' "$SRC/docs/job-reference.md"), $(sed -nE 's/^\| r_min \|.*\| ([^|]+) \|$/\1/p' "$SRC/docs/job-reference.md")"
[ -n "$used" ] && [ "$used" = "$documented" ] || fail "hand-info defaults '$used', docs/job-reference.md's job defaults '$documented'"

# broken hand.yaml: unknown key -> exit 2, message names file and key
mkdir -p "$TMP/broken"
cp "$SRC/hands/sah/sah.urdf" "$TMP/broken/"
sed 's/^name: sah/name: sah\nfinger_count: 4/' "$SRC/hands/sah/hand.yaml" >"$TMP/broken/hand.yaml"
"$BIN" hand-info "$TMP/broken/hand.yaml" >"$TMP/broken.txt" 2>&1
code=$?
[ "$code" -eq 2 ] || { cat "$TMP/broken.txt"; fail "broken hand.yaml: exit $code, expected 2"; }
grep -q "broken/hand.yaml" "$TMP/broken.txt" || fail "message does not name the file: $(cat "$TMP/broken.txt")"
grep -q "finger_count" "$TMP/broken.txt" || fail "message does not name the key: $(cat "$TMP/broken.txt")"
# hand-init: a starter hand.yaml for a shipped URDF finds the fingers and the thumb (the shipped
# hand.yaml's first finger), loads, and plans link-contact grasps that verify; it never
# overwrites a file, and prints hand-info's self-collision report
for hand in allegro barrett; do
  mkdir -p "$TMP/init_$hand"
  "$BIN" hand-init "$SRC/hands/$hand/$hand.urdf" --palm palm --out "$TMP/init_$hand/hand.yaml" >"$TMP/init_$hand.out" 2>&1 ||
    fail "hand-init $hand: $(cat "$TMP/init_$hand.out")"
  thumb=$(sed -nE '0,/tip_link:/s/.*tip_link: ([A-Za-z0-9_]+).*/\1/p' "$SRC/hands/$hand/hand.yaml")
  first=$(sed -nE '0,/tip_link:/s/.*tip_link: ([A-Za-z0-9_]+).*/\1/p' "$TMP/init_$hand/hand.yaml")
  [ -n "$thumb" ] && [ "$thumb" = "$first" ] || fail "hand-init $hand: first finger '$first', the shipped thumb is '$thumb'"
  [ "$(grep -c 'tip_link:' "$TMP/init_$hand/hand.yaml")" -eq "$(grep -c 'tip_link:' "$SRC/hands/$hand/hand.yaml")" ] || fail "hand-init $hand: finger count"
  # the thumb's tip sphere fitted to its geometry: within 1 mm of the shipped one, written by hand
  r_ship=$(grep -m1 'tip_radius:' "$SRC/hands/$hand/hand.yaml" | sed -E 's/.*tip_radius: ([0-9.]+).*/\1/')
  r_init=$(grep -m1 'tip_radius:' "$TMP/init_$hand/hand.yaml" | sed -E 's/.*tip_radius: ([0-9.]+).*/\1/')
  awk -v a="$r_ship" -v b="$r_init" 'BEGIN { d = a - b; exit !(d < 0.001 && d > -0.001) }' || fail "hand-init $hand: tip radius $r_init, shipped $r_ship"
  # no motions: the Barrett's link grasps get no way in (docs/method.md, "The way in and out")
  printf '%s\n' "hand: $TMP/init_$hand/hand.yaml" "object: $SRC/objects/mug.yaml" "frames: surface" "surface_points: 60" "rolls: 8" \
    "min_epsilon: 0" "contacts: links" "motion: {plan: false}" "output:" "  dir: $TMP/init_out_$hand" "  name: mug" "  formats: [yaml]" "  scenes: 0" > "$TMP/init_$hand.job.yaml"
  GRASPGEN_CACHE="$TMP/cache" "$BIN" "$TMP/init_$hand.job.yaml" --quiet > /dev/null 2>"$TMP/init_$hand.err" || fail "job with hand-init's $hand: $(cat "$TMP/init_$hand.err")"
  n=$(sed -nE 's/.*"written": ([0-9]+).*/\1/p' "$TMP/init_out_$hand/mug.summary.json")
  [ "${n:-0}" -ge 1 ] || fail "hand-init $hand: no grasp planned"
  "$BIN" verify "$TMP/init_out_$hand/mug.yaml" > /dev/null 2>&1 || fail "hand-init $hand: the grasps do not verify"
done
"$BIN" hand-init "$SRC/hands/allegro/allegro.urdf" --palm palm --out "$TMP/init_allegro/hand.yaml" >/dev/null 2>&1
[ $? -eq 2 ] || fail "hand-init over an existing file: expected exit 2"
grep -q "^self-collision (0 allowed pairs; 200 configurations" "$TMP/allegro.txt" || fail "hand-info: no self-collision report"

# missing file -> exit 2
"$BIN" hand-info "$TMP/none.yaml" >/dev/null 2>&1
[ $? -eq 2 ] || fail "missing hand.yaml: expected exit 2"

# a hand the job refuses (exit 2) is refused by hand-info with the same message, not an internal
# error: a finger without workspace spheres (r_min too large), one finger only
job() {  # job FILE HAND EXTRA
  printf 'hand: %s\nobject: %s\ncache_dir: %s\nsurface_points: 10\nrolls: 2\n%s\noutput: {dir: %s, scenes: 0}\n' \
    "$2" "$SRC/objects/sphere.yaml" "$TMP/cache" "$3" "$TMP/out" >"$1"
}
same_refusal() {  # same_refusal LABEL NEEDLE JOB HAND-INFO-ARGS...
  local label=$1 needle=$2 jobfile=$3; shift 3
  "$BIN" "$jobfile" --quiet >/dev/null 2>"$TMP/job.err"
  local rc=$?
  [ $rc -eq 2 ] || fail "$label: the job exits $rc, expected 2: $(cat "$TMP/job.err")"
  "$BIN" hand-info "$@" --ik-targets 10 >/dev/null 2>"$TMP/info.err"
  rc=$?
  [ $rc -eq 2 ] || fail "$label: hand-info exits $rc, expected 2: $(cat "$TMP/info.err")"
  grep -qF "$needle" "$TMP/job.err" || fail "$label: job message $(cat "$TMP/job.err")"
  grep -qF "$needle" "$TMP/info.err" || fail "$label: hand-info message $(cat "$TMP/info.err")"
}
job "$TMP/rmin.yaml" "$SRC/hands/sah/hand.yaml" "r_min: 0.5"
same_refusal "no workspace sphere" ": finger 'thumb' got no workspace sphere (fix: lower r_min or raise k_max)" \
  "$TMP/rmin.yaml" "$SRC/hands/sah/hand.yaml" --r-min 0.5 --cache-dir "$TMP/cache"
mkdir -p "$TMP/one"
cp "$SRC/hands/sah/sah.urdf" "$TMP/one/"
sed '/^  - name: fore$/,$d' "$SRC/hands/sah/hand.yaml" >"$TMP/one/hand.yaml"
job "$TMP/one.yaml" "$TMP/one/hand.yaml" ""
same_refusal "one finger" "$TMP/one/hand.yaml:fingers: expected the thumb and at least one other finger, got 1 finger" \
  "$TMP/one.yaml" "$TMP/one/hand.yaml"
echo "PASS"
