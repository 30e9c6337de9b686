#!/usr/bin/env bash
# Outputs replaced as a set: a run killed with SIGKILL at random moments (bounded loop) leaves
# either the previous set or the new one, never a mix, and no temporary file beside them (a kill
# during the final move leaves the commit record, which the next run of the name completes);
# SIGTERM removes the staging folder; fewer scenes remove the old ones; an unwritable output
# folder fails at once (exit 2) and an unwritable cache folder is only a warning.
# usage: bash atomic_outputs.sh BIN_DIR SOURCE_DIR
set -u
bin="$1/graspgen"
src=$(cd "$2" && pwd)
source "$(dirname "$0")/common/check.sh"

job() {  # job FILE SEED SCENES
  sah_job "$1" box <<JOB
frames: grid
positions: 27
orientations: 72
seed: $2
output: {dir: $tmp/out, name: box, scenes: $3}
JOB
}
job "$tmp/old.yaml" 1 3
job "$tmp/new.yaml" 2 1
# reference sets
"$bin" "$tmp/old.yaml" --quiet --out "$tmp/ref_old" >/dev/null 2>&1
check "reference old run" test $? -eq 0
"$bin" "$tmp/new.yaml" --quiet --out "$tmp/ref_new" >/dev/null 2>&1
check "reference new run" test $? -eq 0
check "the old set has more scenes" test "$(ls "$tmp/ref_old" | grep -c ply)" -gt "$(ls "$tmp/ref_new" | grep -c ply)"

# the set in $tmp/out is exactly ref_old or exactly ref_new (names and bytes; the summary by seed)
same_as() {
  [ "$(ls "$tmp/out")" = "$(ls "$1")" ] || return 1
  for f in $(ls "$1"); do
    case "$f" in
      *.summary.json) grep -q "\"seed\": $2" "$tmp/out/$f" || return 1 ;;
      *) cmp -s "$tmp/out/$f" "$1/$f" || return 1 ;;
    esac
  done
}
t0=$(date +%s%N)
"$bin" "$tmp/old.yaml" --quiet >/dev/null 2>&1
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
check "old set in place" same_as "$tmp/ref_old" 1
mixed=0; rolled=0; kills=0
for i in $(seq 1 16); do
  delay=$(( (RANDOM % (ms + 50)) ))
  "$bin" "$tmp/new.yaml" --quiet >/dev/null 2>&1 &
  pid=$!
  sleep "$(printf '0.%03d' $((delay % 1000)))"; [ $delay -ge 1000 ] && sleep $((delay / 1000))
  kill -9 $pid 2>/dev/null && kills=$((kills + 1))
  wait $pid 2>/dev/null
  if ls -a "$tmp/out" | grep -q '\.tmp\.'; then echo "stray temporary after kill at $delay ms"; mixed=1; fi
  if [ -f "$tmp/out/.box.staging/COMMIT" ]; then
    rolled=$((rolled + 1))   # killed inside the final move: the next run completes it
  elif ! same_as "$tmp/ref_old" 1 && ! same_as "$tmp/ref_new" 2; then
    echo "mixed set after kill at $delay ms: $(ls "$tmp/out" | tr '\n' ' ')"; mixed=1
  fi
  # back to the old set for the next round
  "$bin" "$tmp/old.yaml" --quiet >/dev/null 2>&1
  same_as "$tmp/ref_old" 1 || { echo "old set not restored after round $i"; mixed=1; }
done
echo "     $kills kills over ${ms} ms runs, $rolled inside the final move"
check "no mix of old and new files after kill -9" test $mixed -eq 0
check "no staging folder left by a finished run" test ! -e "$tmp/out/.box.staging"

# fewer scenes: the old graspK.ply are gone
"$bin" "$tmp/new.yaml" --quiet >/dev/null 2>&1
check "new set replaces the old one (stale scenes removed)" same_as "$tmp/ref_new" 2

# SIGTERM while planning: no staging folder, no temporary, the set untouched
"$bin" "$tmp/old.yaml" --quiet >/dev/null 2>&1 &
pid=$!
sleep 0.3; kill -TERM $pid 2>/dev/null; wait $pid 2>/dev/null
check "SIGTERM leaves no staging folder" test ! -e "$tmp/out/.box.staging"
check "SIGTERM leaves no temporary" sh -c "! ls -a '$tmp/out' | grep -q '\.tmp\.'"

# an unwritable output folder fails before planning; an unwritable cache is a warning (a path
# below a regular file cannot be created, even by root)
echo x >"$tmp/afile"
t0=$(date +%s%N)
"$bin" "$tmp/new.yaml" --quiet --out "$tmp/afile/sub" >/dev/null 2>"$tmp/ro.err"
rc=$?
check "unwritable output folder: exit 2 (got $rc)" test $rc -eq 2
check "unwritable output folder: refused before planning" test $(( ($(date +%s%N) - t0) / 1000000 )) -lt 1500
sed "s#cache_dir: .*#cache_dir: $tmp/afile/cache#" "$tmp/new.yaml" >"$tmp/rocache.yaml"
"$bin" "$tmp/rocache.yaml" --out "$tmp/rc" >/dev/null 2>"$tmp/rc.err"
rc=$?
check "unwritable cache folder: exit 0 (got $rc)" test $rc -eq 0
check "unwritable cache folder: a warning" contains "$tmp/rc.err" "warning: workspace cache not written"
exit $fail
