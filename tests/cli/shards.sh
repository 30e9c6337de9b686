#!/usr/bin/env bash
# Shards: for 1, 2, 3 and 7 shards the merged CSV and YAML are byte-identical to the
# unsharded run's (also with duplicate removal and thinning); missing, duplicated, foreign
# (other seed, other parameters), cut or stale parts are refused with exit 2 naming the part and
# leave no list; a rerun keeps complete parts and redoes a cut one; a shard killed with SIGKILL
# and rerun gives the same bytes.
# usage: bash shards.sh BIN_DIR SOURCE_DIR
set -u
bin="$1/graspgen"
src=$(cd "$2" && pwd)
source "$(dirname "$0")/common/check.sh"

job() {  # job FILE ROLLS EXTRA
  sah_job "$1" sphere <<JOB
surface_points: 40
rolls: $2
seed: 3
threads: 1
output: {dir: $tmp/full, name: sph, scenes: 1}
$3
JOB
}
job "$tmp/j.yaml" 4 "remove_duplicates: true"
"$bin" "$tmp/j.yaml" --quiet >/dev/null 2>"$tmp/err"
check "unsharded run" test $? -eq 0
n_full=$(($(wc -l <"$tmp/full/sph.csv") - 1))
check "the unsharded list has many grasps ($n_full)" test "$n_full" -ge 40
counts() { sed -n '/"counts"/,/}/p' "$1"; }

shard_all() {  # shard_all N OUT: every shard of N into OUT
  for k in $(seq 1 "$1"); do "$bin" "$tmp/j.yaml" --quiet --shard "$k/$1" --out "$2" >/dev/null 2>>"$tmp/err" || return 1; done
}
for n in 1 2 3 7; do
  shard_all $n "$tmp/p$n"
  check "$n shards planned" test $? -eq 0
  "$bin" merge "$tmp/m$n" "$tmp"/p$n/sph.part-*-of-$n --quiet >/dev/null 2>>"$tmp/err"
  check "$n shards merged" test $? -eq 0
  check "$n shards: CSV byte-identical" cmp -s "$tmp/full/sph.csv" "$tmp/m$n/sph.csv"
  check "$n shards: YAML byte-identical" cmp -s "$tmp/full/sph.yaml" "$tmp/m$n/sph.yaml"
  check "$n shards: same stage counts" test "$(counts "$tmp/full/sph.summary.json")" = "$(counts "$tmp/m$n/sph.summary.json")"
  check "$n shards: same scene" cmp -s "$tmp/full/sph.grasp1.ply" "$tmp/m$n/sph.grasp1.ply"
done
# the split is by frame index: shard k of 3 holds only frames f with f mod 3 = k - 1
frames_ok=1
for k in 1 2 3; do
  for f in $(awk '$1 == "grasp" { print $2 }' "$tmp/p3/sph.part-$k-of-3"); do
    [ $((f % 3)) -eq $((k - 1)) ] || frames_ok=0
  done
done
check "shard k of 3 holds frames f mod 3 = k-1" test $frames_ok -eq 1

# thinning ranks the union too
job "$tmp/t.yaml" 4 "thin_to: 12"
sed -i "s|dir: $tmp/full|dir: $tmp/thin_full|" "$tmp/t.yaml"
"$bin" "$tmp/t.yaml" --quiet >/dev/null 2>>"$tmp/err"
for k in 1 2 3; do "$bin" "$tmp/t.yaml" --quiet --shard $k/3 --out "$tmp/tp" >/dev/null 2>>"$tmp/err"; done
"$bin" merge "$tmp/tm" "$tmp"/tp/sph.part-*-of-3 --quiet --threads 2 >/dev/null 2>>"$tmp/err"
check "thinned list: merge of 3 (2 threads) byte-identical" cmp -s "$tmp/thin_full/sph.yaml" "$tmp/tm/sph.yaml"

refused() {  # refused NAME NEEDLE PARTS...: exit 2, the message holds NEEDLE, no list written
  local name=$1 needle=$2; shift 2
  rm -rf "$tmp/bad"
  "$bin" merge "$tmp/bad" "$@" --quiet >/dev/null 2>"$tmp/merr"
  local code=$?
  check "$name: exit 2 (got $code)" test $code -eq 2
  check "$name: message names $needle" contains "$tmp/merr" "$needle"
  check "$name: no list written" test ! -e "$tmp/bad/sph.csv" -a ! -e "$tmp/bad/sph.yaml"
}
p3="$tmp/p3/sph.part"
refused "missing part" "shard 2/3 of this job is missing" "$p3-1-of-3" "$p3-3-of-3"
refused "duplicated part" "$p3-1-of-3" "$p3-1-of-3" "$p3-2-of-3" "$p3-3-of-3" "$p3-1-of-3"
"$bin" "$tmp/j.yaml" --quiet --shard 2/3 --seed 4 --out "$tmp/seed4" >/dev/null 2>>"$tmp/err"
refused "part of another seed" "$tmp/seed4/sph.part-2-of-3" "$p3-1-of-3" "$tmp/seed4/sph.part-2-of-3" "$p3-3-of-3"
job "$tmp/other.yaml" 5 "remove_duplicates: true"
"$bin" "$tmp/other.yaml" --quiet --shard 2/3 --out "$tmp/other" >/dev/null 2>>"$tmp/err"
refused "part of another job" "$tmp/other/sph.part-2-of-3" "$p3-1-of-3" "$tmp/other/sph.part-2-of-3" "$p3-3-of-3"
refused "parts of another shard count" "$p3-1-of-3" "$p3-1-of-3" "$tmp/p2/sph.part-2-of-2"
head -c 2000 "$p3-2-of-3" >"$tmp/cut.part"
refused "cut part" "$tmp/cut.part" "$p3-1-of-3" "$tmp/cut.part" "$p3-3-of-3"
sed '0,/^grasp /s/^grasp \([0-9]*\) /grasp \1 9/' "$p3-2-of-3" >"$tmp/edited.part"
refused "edited part" "$tmp/edited.part" "$p3-1-of-3" "$tmp/edited.part" "$p3-3-of-3"
refused "not a part" "$tmp/j.yaml" "$tmp/j.yaml"
# parts edited behind a valid seal (re-sealed): refused with the list reader's rules and against
# the job's hand, naming the part (a merge never writes a list its reader or graspselect refuses)
reseal() {  # reseal IN OUT PYTHON-EXPR: OUT = IN with its first grasp's lines edited by EXPR, sealed again
  python3 - "$@" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
body = text[:text.rindex("check grasps ")]
lines = body.split("\n")
i = next(k for k, l in enumerate(lines) if l.startswith("grasp "))
g, j = lines[i].split(" "), lines[i + 1].split(" ")   # "grasp F rank contacts curvature epsilon X..." and "joints N name value ..."
old = list(j)
exec(sys.argv[3])
lines[i], lines[i + 1] = " ".join(g), " ".join(j)
# a joint renamed in the grasp is renamed in its motion's postures too (the planner's motion
# names the grasp's joints: a part renaming only one of them is refused for that instead)
renamed = {a: b for a, b in zip(old[2::2], j[2::2]) if a != b}
k = i + 2
while k < len(lines) and not lines[k].startswith("grasp "):
    if lines[k].startswith("motion "):
        lines[k] = " ".join(renamed.get(t, t) for t in lines[k].split(" "))
    k += 1
body = "\n".join(lines)
h = 0xcbf29ce484222325
for b in body.encode():
    h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
count = int(text[text.rindex("check grasps "):].split()[2])
open(sys.argv[2], "w").write(body + "check grasps %d digest %016x\n" % (count, h))
PY
}
reseal "$p3-2-of-3" "$tmp/same.part" "pass"
"$bin" merge "$tmp/resealed_ok" "$p3-1-of-3" "$tmp/same.part" "$p3-3-of-3" --quiet >/dev/null 2>"$tmp/merr"
check "precondition: a part re-sealed unchanged merges" test $? -eq 0
reseal "$p3-2-of-3" "$tmp/nan.part" "g[5] = 'nan'"
refused "re-sealed part with a nan epsilon" "$tmp/nan.part: not a readable graspgen part file: grasp 1 (frame" "$p3-1-of-3" "$tmp/nan.part" "$p3-3-of-3"
check "... says what" contains "$tmp/merr" "expected a finite epsilon, got nan"
reseal "$p3-2-of-3" "$tmp/inf.part" "j[3] = 'inf'"
refused "re-sealed part with an infinite joint" "$tmp/inf.part: not a readable graspgen part file: grasp 1" "$p3-1-of-3" "$tmp/inf.part" "$p3-3-of-3"
reseal "$p3-2-of-3" "$tmp/rot.part" "g[6] = '0x1p+1'"
refused "re-sealed part with a palm rotation that is not one" "expected a palm rotation" "$p3-1-of-3" "$tmp/rot.part" "$p3-3-of-3"
reseal "$p3-2-of-3" "$tmp/joint.part" "j[2] = '\"bogus\"'"
refused "re-sealed part with an unknown joint" "$tmp/joint.part:grasp of frame" "$p3-1-of-3" "$tmp/joint.part" "$p3-3-of-3"
check "... names the joint" contains "$tmp/merr" "unknown joint 'bogus'"
reseal "$p3-2-of-3" "$tmp/limit.part" "j[3] = '0x1p+5'"
refused "re-sealed part with a joint outside its limits" "outside its limits" "$p3-1-of-3" "$tmp/limit.part" "$p3-3-of-3"
for bad in 0/3 4/3 3 a/b 1/0 -1/2; do
  "$bin" "$tmp/j.yaml" --quiet --shard "$bad" --out "$tmp/badshard" >/dev/null 2>"$tmp/serr"
  check "--shard $bad: exit 2" test $? -eq 2
done
check "a bad --shard writes nothing" test ! -e "$tmp/badshard/sph.part-1-of-3"
# a job changed after its parts were planned
cp -r "$tmp/p2" "$tmp/stale"
job "$tmp/j.yaml" 4 "remove_duplicates: false"
refused "parts of a changed job" "changed since the parts were planned" "$tmp"/stale/sph.part-*-of-2
job "$tmp/j.yaml" 4 "remove_duplicates: true"

# resume: complete parts are kept, a cut one is planned again
before=$(stat -c %Y.%s "$p3-1-of-3")
"$bin" "$tmp/j.yaml" --shard 1/3 --out "$tmp/p3" >"$tmp/out" 2>>"$tmp/err"
check "a complete part is kept" contains "$tmp/out" "up to date"
check "... unchanged" test "$(stat -c %Y.%s "$p3-1-of-3")" = "$before"
cp "$p3-2-of-3" "$tmp/good.part"
head -c 3000 "$tmp/good.part" >"$p3-2-of-3"
"$bin" "$tmp/j.yaml" --shard 2/3 --out "$tmp/p3" >"$tmp/out" 2>>"$tmp/err"
check "a cut part is planned again" contains "$tmp/out" "wrote:"
nosec() { grep -v '^seconds \|^times \|^check ' "$1"; }
check "... to the same grasps and counts" test "$(nosec "$tmp/good.part")" = "$(nosec "$p3-2-of-3")"
# SIGKILL in the middle of a shard, then a rerun: the same bytes, no temporary left
job "$tmp/k.yaml" 16 ""
sed -i "s|dir: $tmp/full|dir: $tmp/kfull|" "$tmp/k.yaml"
"$bin" "$tmp/k.yaml" --quiet >/dev/null 2>>"$tmp/err"
"$bin" "$tmp/k.yaml" --quiet --shard 1/2 --out "$tmp/k" >/dev/null 2>&1 &
pid=$!
sleep 0.5
kill -9 $pid
wait $pid 2>/dev/null
check "a shard killed mid-run leaves no part" test ! -e "$tmp/k/sph.part-1-of-2"
for k in 1 2; do "$bin" "$tmp/k.yaml" --quiet --shard $k/2 --out "$tmp/k" >/dev/null 2>>"$tmp/err"; done
"$bin" merge "$tmp/km" "$tmp"/k/sph.part-*-of-2 --quiet >/dev/null 2>>"$tmp/err"
check "killed and rerun: YAML byte-identical" cmp -s "$tmp/kfull/sph.yaml" "$tmp/km/sph.yaml"
check "no temporary file left" test -z "$(ls -A "$tmp/k" | grep -v '^sph.part-[12]-of-2$')"
[ $fail -ne 0 ] && { echo "stderr of the runs:"; tail -20 "$tmp/err"; }
exit $fail
