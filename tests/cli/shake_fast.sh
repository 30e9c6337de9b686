#!/usr/bin/env bash
# `graspgen shake --fast` (issue 23) against the full protocol on the golden SAH cylinder job's list
# (tests/golden/jobs/cylinder_sah.yaml, planned motions, 34 grasps: 2 hold, the others slip): the same
# verdicts grasp by grasp, the header says which protocol ran, and the job's shake.fast gives the
# verdicts of graspgen shake --fast.
# usage: shake_fast.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"

sed -e "s#\.\./\.\./\.\./#$src/#g" -e "s#^  dir: .*#  dir: $tmp/plan#" -e 's/^threads: .*/threads: 1/' \
  "$src/tests/golden/jobs/cylinder_sah.yaml" > "$tmp/job.yaml"
"$bin/graspgen" "$tmp/job.yaml" --quiet > /dev/null || fail "planning the golden cylinder job"
list="$tmp/plan/cylinder_sah.yaml"
n=$(grep -c '^  - rank:' "$list")
[ "$n" -ge 3 ] || fail "precondition: the golden cylinder job should give at least 3 grasps, got $n"
"$bin/graspgen" shake "$list" --out "$tmp/full/l.yaml" --threads 1 --quiet > /dev/null || fail "shake, full protocol"
"$bin/graspgen" shake "$list" --out "$tmp/fast/l.yaml" --threads 1 --fast --quiet > /dev/null || fail "shake --fast"
verdicts() { grep -o '    shake: {pass: [a-z]*' "$1"; }
[ "$(verdicts "$tmp/full/l.yaml" | wc -l)" -eq "$n" ] || fail "not every grasp has a verdict"
verdicts "$tmp/full/l.yaml" | grep -q true || fail "precondition: some grasp of the golden list should hold"
verdicts "$tmp/full/l.yaml" | grep -q false || fail "precondition: some grasp of the golden list should slip"
cmp -s <(verdicts "$tmp/full/l.yaml") <(verdicts "$tmp/fast/l.yaml") ||
  fail "the fast protocol's verdicts differ from the full one's: $(paste -d' ' <(verdicts "$tmp/full/l.yaml") <(verdicts "$tmp/fast/l.yaml") | tr -s ' ' | tr '\n' ';')"
grep -q 'shake.fast: "true"' "$tmp/fast/l.yaml" || fail "the fast list's header does not say so"
grep -q 'shake.fast' "$tmp/full/l.yaml" && fail "the full list's header names the fast protocol"
# the job's key: the same verdicts as graspgen shake --fast (the job shakes the grasps in memory:
# drifts may differ in the last digits, verdicts not)
printf '%s\n' "shake: {enabled: true, fast: true}" >> "$tmp/job.yaml"
"$bin/graspgen" "$tmp/job.yaml" --out "$tmp/job" --quiet > /dev/null || fail "job with shake.fast"
grep -q 'shake.fast: "true"' "$tmp/job/cylinder_sah.yaml" || fail "the job's list header does not say shake.fast"
cmp -s <(verdicts "$tmp/job/cylinder_sah.yaml") <(verdicts "$tmp/fast/l.yaml") || fail "the job's fast verdicts differ from graspgen shake --fast's"
echo "ok: $n grasps, the same verdicts"
