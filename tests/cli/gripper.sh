#!/usr/bin/env bash
# The shipped parallel gripper (hands/franka_hand, contacts: pads) plans from the command line on
# the mug and the cylinder, every written grasp passes `graspgen verify`, the header records the
# soft-finger parameters, the shake runs on the list; a hand that is no gripper is refused (exit
# 2, its hand.yaml named, nothing written).
# usage: gripper.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"

for obj in mug cylinder; do
  printf '%s\n' "hand: $src/hands/franka_hand/hand.yaml" "object: $src/objects/$obj.yaml" "contacts: pads" \
    "surface_points: 60" "rolls: 4" "seed: 1" "threads: 2" "output: {dir: $tmp/out, name: $obj, scenes: 1}" > "$tmp/$obj.yaml"
  "$bin/graspgen" "$tmp/$obj.yaml" --quiet > "$tmp/$obj.out" 2>&1 || { cat "$tmp/$obj.out"; fail "$obj: planning"; }
  list="$tmp/out/$obj.yaml"
  n=$(grep -c '^  - rank:' "$list")
  [ "$n" -ge 10 ] || fail "$obj: expected at least 10 grasps of the gripper, got $n"
  "$bin/graspgen" verify "$list" > "$tmp/$obj.verify" || { cat "$tmp/$obj.verify"; fail "$obj: verify"; }
  grep -q "$n of $n grasps pass" "$tmp/$obj.verify" || fail "$obj: verify does not pass all $n"
  grep -q 'contacts: "pads"' "$list" || fail "$obj: the header does not say contacts: pads"
  grep -q 'min_contacts: "2"' "$list" || fail "$obj: min_contacts should default to 2 for pads"
  grep -q 'torsional_friction: "0.0025' "$list" || fail "$obj: the header lacks the derived torsional friction (2/3 x 0.5 x 7.5 mm)"
  # two pad contacts per grasp, on the fingers' links
  [ "$(grep -c 'finger: left, status: contact, link: panda_leftfinger' "$list")" -eq "$n" ] || fail "$obj: a left pad contact is missing"
  [ "$(grep -c 'finger: right, status: contact, link: panda_rightfinger' "$list")" -eq "$n" ] || fail "$obj: a right pad contact is missing"
  [ -s "$tmp/out/$obj.grasp1.ply" ] || fail "$obj: no scene"
done

# the shake reads the list's torsional friction and records it; replayed (approach, close, the
# squeeze posture under position control), the best 8 of the cylinder hold: the prismatic
# fingers press with up to shake.max_force (20 N), recorded. Capped at max_torque's 1 (as N),
# the squeeze posture's 10 N came to a tenth and none held (0 of 8)
"$bin/graspgen" shake "$tmp/out/cylinder.yaml" --first 8 --out "$tmp/shaken/cyl.yaml" > "$tmp/shake.out" 2>&1 || { cat "$tmp/shake.out"; fail "shake"; }
grep -q 'shake.torsional_friction: "0.0025' "$tmp/shaken/cyl.yaml" || fail "the shake does not record the torsional friction"
grep -q 'shake.max_force: "20"' "$tmp/shaken/cyl.yaml" || fail "the shake does not record the prismatic force limit"
grep -q '8 replayed from their motion' "$tmp/shake.out" || { cat "$tmp/shake.out"; fail "the shake did not replay the gripper's motions"; }
held=$(sed -n 's/.*: \([0-9]*\) of 8 grasps hold.*/\1/p' "$tmp/shake.out")
[ "${held:-0}" -ge 7 ] || { cat "$tmp/shake.out"; fail "the replayed gripper holds ${held:-0} of the cylinder's best 8 (expected >= 7)"; }

# not a gripper: exit 2, the hand file named, no list
printf '%s\n' "hand: $src/hands/sah/hand.yaml" "object: $src/objects/mug.yaml" "contacts: pads" \
  "output: {dir: $tmp/bad, name: sah}" > "$tmp/bad.yaml"
"$bin/graspgen" "$tmp/bad.yaml" --quiet > "$tmp/bad.out" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$tmp/bad.out"; fail "SAH with contacts: pads: expected exit 2, got $rc"; }
grep -q 'hands/sah/hand.yaml' "$tmp/bad.out" || fail "the message does not name the hand.yaml"
grep -q 'exactly two fingers' "$tmp/bad.out" || fail "the message does not say why"
[ ! -e "$tmp/bad/sah.yaml" ] || fail "a list was written for a refused job"
echo "ok"
