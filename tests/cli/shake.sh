#!/usr/bin/env bash
# `graspgen shake` on a list made by a small job: verdicts in the YAML and CSV, a summary, --keep,
# the same bytes for 1 and 2 threads, the job's shake keys, and bad input (exit 2, nothing written).
# usage: shake.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"

# a small list: SAH on the cylinder, at most 6 grasps
printf '%s\n' "hand: $src/hands/sah/hand.yaml" "object: $src/objects/cylinder.yaml" "frames: grid" "positions: 12" \
  "orientations: 72" "seed: 3" "min_epsilon: 0" "max_grasps: 6" "output: {dir: $tmp/plan, name: cyl, scenes: 0}" > "$tmp/job.yaml"
"$bin/graspgen" "$tmp/job.yaml" --quiet > /dev/null || fail "planning the small job"
list="$tmp/plan/cyl.yaml"
n=$(grep -c '^  - rank:' "$list")
[ "$n" -ge 2 ] || fail "precondition: the small job should give at least 2 grasps, got $n"

"$bin/graspgen" shake "$list" --out "$tmp/s1/cyl.yaml" --threads 1 --quiet > "$tmp/s1.out" || fail "shake, 1 thread"
"$bin/graspgen" shake "$list" --out "$tmp/s2/cyl.yaml" --threads 2 --quiet > /dev/null || fail "shake, 2 threads"
for f in cyl.yaml cyl.csv cyl.shake.json; do [ -s "$tmp/s1/$f" ] || fail "missing output $f"; done
cmp -s "$tmp/s1/cyl.yaml" "$tmp/s2/cyl.yaml" || fail "shaken YAML differs between 1 and 2 threads"
cmp -s "$tmp/s1/cyl.csv" "$tmp/s2/cyl.csv" || fail "shaken CSV differs between 1 and 2 threads"
[ "$(grep -c '    shake: {pass: ' "$tmp/s1/cyl.yaml")" -eq "$n" ] || fail "not every grasp has a shake verdict"
head -1 "$tmp/s1/cyl.csv" | grep -q ',shake_pass,shake_drift_mm,shake_drift_deg' || fail "CSV lacks the shake columns"
grep -q "grasps hold" "$tmp/s1.out" || fail "stdout gives no count"
grep -q '"shaken": '"$n" "$tmp/s1/cyl.shake.json" || fail "summary does not count $n shaken grasps"
grep -q 'shake.mass: "0.2"' "$tmp/s1/cyl.yaml" || fail "the header does not record the shake mass"
passed=$(grep -c 'shake: {pass: true' "$tmp/s1/cyl.yaml")
# the shaken list reads back (verify re-checks it) and --keep writes the survivors only
"$bin/graspgen" verify "$tmp/s1/cyl.yaml" --quiet > /dev/null || fail "verify of the shaken list"
"$bin/graspgen" shake "$list" --out "$tmp/keep/cyl.yaml" --keep --quiet > /dev/null || fail "shake --keep"
[ "$(grep -c '^  - rank:' "$tmp/keep/cyl.yaml" || true)" -eq "$passed" ] || fail "--keep: expected $passed grasps"
grep -q 'pass: false' "$tmp/keep/cyl.yaml" && fail "--keep wrote a grasp that slips"
# the same test from the job, after ranking
printf '%s\n' "shake: {enabled: true, mass: 0.2}" >> "$tmp/job.yaml"
"$bin/graspgen" "$tmp/job.yaml" --out "$tmp/jobshake" --quiet > /dev/null || fail "job with shake.enabled"
grep -q '"shake_passed": '"$passed" "$tmp/jobshake/cyl.summary.json" || fail "job summary: expected shake_passed $passed"
# (the job shakes the grasps in memory, graspgen shake the ones read back from the quaternions: the
# drifts may differ in the last digits, the verdicts must not)
cmp -s <(grep -o '    shake: {pass: [a-z]*' "$tmp/jobshake/cyl.yaml") <(grep -o '    shake: {pass: [a-z]*' "$tmp/s1/cyl.yaml") ||
  fail "the job's shake verdicts differ from graspgen shake's"
# shake.candidates: the best N only, the holding ones of them first, then the unshaken rest, then
# the ones that slip; --first N shakes and writes the first N
if [ "$n" -ge 3 ]; then
  sed -i 's/^shake: .*/shake: {enabled: true, candidates: 2}/' "$tmp/job.yaml"
  "$bin/graspgen" "$tmp/job.yaml" --out "$tmp/jobcand" --quiet > /dev/null || fail "job with shake.candidates"
  [ "$(grep -c '    shake: {pass: ' "$tmp/jobcand/cyl.yaml")" -eq 2 ] || fail "shake.candidates 2: expected 2 shaken grasps"
  [ "$(grep -c '^  - rank:' "$tmp/jobcand/cyl.yaml")" -eq "$n" ] || fail "shake.candidates: expected all $n grasps written"
  c=$(head -1 "$tmp/jobcand/cyl.csv" | tr ',' '\n' | grep -n '^shake_pass$' | cut -d: -f1)
  order=$(awk -F, -v c="$c" 'NR > 1 {print ($c == "" ? "u" : ($c == 1 ? "h" : "s"))}' "$tmp/jobcand/cyl.csv" | tr -d '\n')
  [[ "$order" =~ ^h*u*s*$ ]] || fail "shake.candidates: expected holding, unshaken, slipping in that order, got $order"
  "$bin/graspgen" shake "$list" --first 2 --out "$tmp/first/cyl.yaml" --quiet > /dev/null || fail "shake --first 2"
  [ "$(grep -c '^  - rank:' "$tmp/first/cyl.yaml")" -eq 2 ] || fail "--first 2: expected 2 grasps"
fi

# bad input: exit 2, a message, nothing written
"$bin/graspgen" shake "$tmp/nope.yaml" --out "$tmp/bad1/x.yaml" 2> "$tmp/bad1.err" > /dev/null
[ $? -eq 2 ] || fail "missing list: expected exit 2"
grep -q "nope.yaml" "$tmp/bad1.err" || fail "missing list: message does not name it"
"$bin/graspgen" shake "$list" --mass -1 --out "$tmp/bad2/x.yaml" 2> "$tmp/bad2.err" > /dev/null
[ $? -eq 2 ] || fail "negative mass: expected exit 2"
grep -q "mass" "$tmp/bad2.err" || fail "negative mass: message does not name the option"
"$bin/graspgen" shake "$list" --preset mujoco --out "$tmp/bad4/x.yaml" 2> "$tmp/bad4.err" > /dev/null
[ $? -eq 2 ] || fail "unknown preset: expected exit 2"
grep -q "dexgraspbench" "$tmp/bad4.err" || fail "unknown preset: message does not name the presets"
[ ! -e "$tmp/bad1" ] && [ ! -e "$tmp/bad2" ] && [ ! -e "$tmp/bad4" ] || fail "output written despite bad input"
# the dexgraspbench preset: its numbers in the summary, a flag given over them
"$bin/graspgen" shake "$list" --first 1 --preset dexgraspbench --mass 0.3 --out "$tmp/dgb/cyl.yaml" --quiet > /dev/null || fail "shake --preset dexgraspbench"
json="$tmp/dgb/cyl.shake.json"
grep -q '"preset": "dexgraspbench"' "$json" && grep -q '"load_frame": "object"' "$json" && grep -q '"max_drift_mm": "50"' "$json" \
  && grep -q '"friction": "0.6"' "$json" && grep -q '"mass": "0.3"' "$json" || fail "dexgraspbench preset: its values not in $json"
printf '%s\n' "hand: $src/hands/sah/hand.yaml" "object: $src/objects/cylinder.yaml" "shake: {enabld: true}" > "$tmp/badjob.yaml"
"$bin/graspgen" "$tmp/badjob.yaml" --out "$tmp/bad3" --quiet 2> "$tmp/bad3.err" > /dev/null
[ $? -eq 2 ] || fail "unknown shake key: expected exit 2"
grep -q "enabld" "$tmp/bad3.err" || fail "unknown shake key: message does not name it"
echo "shake: all checks passed"
