#!/usr/bin/env bash
# The independent MuJoCo replay (mujoco_replay): the Franka gripper squeezing the box holds it;
# --multiccd gives its flat pad more contact points; the same grasp with the hand moved 30 cm away
# (fingers close on air) does not hold; an edited list is refused unless --unsealed; --start
# pregrasp refuses a list without motion (exit 2); a mug grasp of the SAH replays in every mode;
# the results do not depend on the thread count; the mug's pieces keep its cavity and its
# handle's hole.
# usage: replay_test.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"
[ -x "$bin/mujoco_replay" ] || fail "no $bin/mujoco_replay"
# independent: no graspgen header, no graspgen library
! grep -l '#include [<"]graspgen' "$src"/tests/independent/mujoco_replay/*.[ch]pp || fail "the replay includes graspgen code"
! grep -q 'graspgen_' "$src/tests/independent/mujoco_replay/CMakeLists.txt" || fail "the replay links a graspgen library"

# the gripper on the box (lists from graspgen; the replay reads only the files)
printf '%s\n' "hand: $src/hands/franka_hand/hand.yaml" "object: $src/objects/box.yaml" "contacts: pads" \
  "surface_points: 40" "rolls: 4" "seed: 1" "threads: 2" "output: {dir: $tmp/out, name: box, scenes: 0}" > "$tmp/box.yaml"
"$bin/graspgen" "$tmp/box.yaml" --quiet > "$tmp/plan.out" 2>&1 || { cat "$tmp/plan.out"; fail "planning the box"; }
"$bin/mujoco_replay" "$tmp/out/box.yaml" --first 2 --csv "$tmp/box.csv" --json "$tmp/box.json" > "$tmp/box.out" 2>&1 \
  || { cat "$tmp/box.out"; fail "replay of the box list"; }
grep -q '^held 2/2 replayed, moved>10mm 0$' "$tmp/box.out" || { cat "$tmp/box.out"; fail "the squeezing gripper grasps should hold"; }
[ "$(sed -n 2p "$tmp/box.csv" | cut -d, -f1,2)" = "1,1" ] || fail "CSV row 1 should be rank 1, held 1"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['summary']=={'replayed':2,'held':2,'moved_over_10mm':0}, j['summary']" \
  "$tmp/box.json" || fail "JSON summary"

# --multiccd reaches MuJoCo: a pad flat on the box's face touches it at more points than one per
# piece (REPLAY_DEBUG lists the contacts at the end of the squeeze), and the grasps still hold
pads() { REPLAY_DEBUG=1 "$bin/mujoco_replay" "$tmp/out/box.yaml" --first 1 --threads 1 "$@" 2>&1 >"$tmp/pads.out" |
         sed -n '/^squeezed:/{n;p;}' | grep -o 'panda_leftfinger(' | wc -l; }
single=$(pads) multi=$(pads --multiccd)
[ "$single" -gt 0 ] || fail "no left pad contact at the end of the squeeze (REPLAY_DEBUG)"
[ "$multi" -gt "$single" ] || fail "--multiccd should give the pad more contact points ($multi, without it $single)"
grep -q 'protocol main + multiccd' "$tmp/pads.out" || { cat "$tmp/pads.out"; fail "the summary should name --multiccd"; }
grep -q '^held 1/1 replayed' "$tmp/pads.out" || { cat "$tmp/pads.out"; fail "the box grasp should hold with --multiccd"; }

# fingers that do not touch: the palm 30 cm off along x
python3 - "$tmp/out/box.yaml" "$tmp/air.yaml" <<'PY' || fail "editing the list"
import re, sys
text = open(sys.argv[1]).read()
def shift(m):
    x = float(m.group(1)) + 0.3
    return "palm_position: [%r," % x
open(sys.argv[2], "w").write(re.sub(r"palm_position: \[([-0-9.e]+),", shift, text, count=1))
PY
"$bin/mujoco_replay" "$tmp/air.yaml" --first 1 > "$tmp/air.out" 2>&1
[ $? -eq 2 ] || { cat "$tmp/air.out"; fail "an edited list should be refused (seal) with exit 2"; }
grep -q 'seal' "$tmp/air.out" || fail "the refusal should name the seal"
"$bin/mujoco_replay" "$tmp/air.yaml" --first 1 --unsealed --csv "$tmp/air.csv" > "$tmp/air.out" 2>&1 || { cat "$tmp/air.out"; fail "replay of the edited list"; }
grep -q '^held 0/1 replayed' "$tmp/air.out" || { cat "$tmp/air.out"; fail "fingers closing on air must not hold"; }

# the planner's own way in (graspgen plans a motion for every grasp): replayed from the stand-off
"$bin/mujoco_replay" "$tmp/out/box.yaml" --first 2 --start pregrasp > "$tmp/own.out" 2>&1 || { cat "$tmp/own.out"; fail "replay of the planned motions"; }
grep -q '^held 2/2 replayed, moved>10mm 0$' "$tmp/own.out" || { cat "$tmp/own.out"; fail "the planned ways in should hold and push nothing"; }

# --start pregrasp needs the list's own motion: a list planned without motions is refused
printf '%s\n' "hand: $src/hands/franka_hand/hand.yaml" "object: $src/objects/box.yaml" "contacts: pads" "motion: {plan: false}" \
  "surface_points: 40" "rolls: 4" "seed: 1" "threads: 2" "output: {dir: $tmp/out, name: plain, scenes: 0}" > "$tmp/plain.yaml"
"$bin/graspgen" "$tmp/plain.yaml" --quiet > "$tmp/plan.out" 2>&1 || { cat "$tmp/plan.out"; fail "planning the box without motions"; }
"$bin/mujoco_replay" "$tmp/out/plain.yaml" --start pregrasp > "$tmp/pre.out" 2>&1
[ $? -eq 2 ] || { cat "$tmp/pre.out"; fail "--start pregrasp on a list without motion: expected exit 2"; }
grep -q 'has no motion' "$tmp/pre.out" || fail "the refusal should say the list has no motion"
[ ! -e "$tmp/pre.csv" ] || fail "output written for a refused run"

# the list's own motion (format /3 keys, added here to the first grasp of the plain list): a straight approach
# along the fingers holds and pushes nothing; one that sweeps a finger through the box pushes it
python3 - "$tmp/out/plain.yaml" "$tmp" <<'PY' || fail "adding motion to the list"
import math, re, sys
text = open(sys.argv[1]).read()
head, first, rest = re.split(r"(?m)^(?=  - rank: )", text, maxsplit=2)[0], *re.split(r"(?m)^(?=  - rank: )", text)[1:3]
w, x, y, z = map(float, re.search(r"palm_quaternion_wxyz: \[([^\]]*)\]", first).group(1).split(","))
zaxis = [2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)]  # the fingers' direction
def motion(direction, distance):
    return ("    motion:\n      pregrasp: {panda_finger_joint1: 0.04, panda_finger_joint2: 0.04}\n"
            "      squeeze: {panda_finger_joint1: 0.02, panda_finger_joint2: 0.02}\n"
            "      approach: {direction: [%r, %r, %r], distance: %r, backoff: 0.02}\n"
            "      retreat: {direction: [0, 0, -1], distance: 0.05}\n" % (*direction, distance))
for name, direction, distance in (("along", zaxis, 0.05), ("sweep", [-1.0, 0.0, 0.0], 0.10)):
    open("%s/%s.yaml" % (sys.argv[2], name), "w").write(head + first + motion(direction, distance) + "check: {}\n")
PY
"$bin/mujoco_replay" "$tmp/along.yaml" --unsealed --start pregrasp --csv "$tmp/along.csv" > "$tmp/along.out" 2>&1 \
  || { cat "$tmp/along.out"; fail "replay of the list's own motion"; }
grep -q '^held 1/1 replayed, moved>10mm 0$' "$tmp/along.out" || { cat "$tmp/along.out"; fail "the straight approach along the fingers should hold and push nothing"; }
[ "$(sed -n 2p "$tmp/along.csv" | cut -d, -f9)" = "0" ] || fail "the list's squeeze should be used (made_squeeze 0)"
"$bin/mujoco_replay" "$tmp/sweep.yaml" --unsealed --start pregrasp > "$tmp/sweep.out" 2>&1 || { cat "$tmp/sweep.out"; fail "replay of the sweep"; }
grep -q 'moved>10mm 1$' "$tmp/sweep.out" || { cat "$tmp/sweep.out"; fail "a finger swept through the box should push it more than 10 mm"; }

# the SAH on the mug (the golden job's list), each start mode; the same results on 2 threads
sed "s|\.\./\.\./\.\./|$src/|; s|dir: .*|dir: $tmp/mug|" "$src/tests/golden/jobs/mug_sah.yaml" > "$tmp/mug.yaml"
"$bin/graspgen" "$tmp/mug.yaml" --quiet > "$tmp/plan.out" 2>&1 || { cat "$tmp/plan.out"; fail "planning the mug"; }
"$bin/mujoco_replay" "$tmp/mug/mug_sah.yaml" --first 2 --csv "$tmp/mug1.csv" > "$tmp/mug.out" 2>&1 || { cat "$tmp/mug.out"; fail "mug replay"; }
grep -q '^held 2/2 replayed' "$tmp/mug.out" || { cat "$tmp/mug.out"; fail "the golden mug grasps 1 and 2 held in the replay (2/2)"; }
"$bin/mujoco_replay" "$tmp/mug/mug_sah.yaml" --first 2 --threads 2 --csv "$tmp/mug2.csv" > /dev/null 2>&1 || fail "mug replay, 2 threads"
cmp -s "$tmp/mug1.csv" "$tmp/mug2.csv" || fail "the results depend on the thread count"
"$bin/mujoco_replay" "$tmp/mug/mug_sah.yaml" --first 1 --start made-pregrasp --csv "$tmp/mugm.csv" > "$tmp/mugm.out" 2>&1 \
  || { cat "$tmp/mugm.out"; fail "mug replay from the made pre-grasp"; }
[ "$(wc -l < "$tmp/mugm.csv")" -eq 2 ] || fail "one row per grasp"
# the mug keeps its concavities: a 3 cm sphere in the cavity (inner radius 3.4 cm) and a 6 mm one
# in the handle's hole touch nothing; one across the wall does (a convex hull would fill both)
probe() { "$bin/mujoco_replay" "$tmp/mug/mug_sah.yaml" --probe "$@" | sed -n 's/^probe touches \([0-9]*\) object pieces$/\1/p'; }
[ "$(probe 0 0 0.06 0.03)" = "0" ] || fail "a sphere inside the mug's cavity touches the object"
[ "$(probe 0.06 0 0.05 0.006)" = "0" ] || fail "a sphere in the handle's hole touches the object"
n=$(probe 0 0 0.06 0.036); [ -n "$n" ] && [ "$n" -gt 0 ] || fail "a sphere across the mug's wall touches nothing"
echo "ok"
