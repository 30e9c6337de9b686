#!/usr/bin/env bash
# The planner's ways in, re-checked by independent code (tests/cli/common/penetration_check.py
# --way-in: its own URDF reader and forward kinematics, the open hand swept along the approach
# from the stand-off and through the close, every link no deeper than 1 mm in the object): the
# Allegro's and the Franka hand's planned motions pass; the same lists with each approach turned
# around (the hand driven through the object) fail.
# usage: way_in.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"
npy=/usr/bin/python3; [ -x "$npy" ] || npy=$(command -v python3) || fail "python3 with numpy and yaml is needed (scripts/setup.sh)"
check="$src/tests/cli/common/penetration_check.py"

for spec in "allegro fingertips" "franka_hand pads"; do
  set -- $spec
  printf '%s\n' "hand: $src/hands/$1/hand.yaml" "object: $src/objects/cylinder.yaml" "contacts: $2" "frames: surface" \
    "surface_points: 30" "rolls: 4" "seed: 1" "threads: 2" "output: {dir: $tmp/out, name: $1, formats: [yaml], scenes: 0}" > "$tmp/$1.yaml"
  "$bin/graspgen" "$tmp/$1.yaml" --quiet > "$tmp/$1.log" 2>&1 || fail "$1: planning: $(cat "$tmp/$1.log")"
  grep -q '^    motion:' "$tmp/out/$1.yaml" || fail "$1: precondition: the list has no motion"
  "$npy" "$check" "$tmp/out/$1.yaml" --grasps 3 --spacing 0.003 --way-in > "$tmp/$1.chk" 2>&1 ||
    fail "$1: a planned way in sinks a link: $(tail -4 "$tmp/$1.chk")"
  grep -q '^0 of 3 grasps with a motion sink a link' "$tmp/$1.chk" || fail "$1: the way in was not checked: $(tail -2 "$tmp/$1.chk")"
  # the approach turned around: the stand-off on the far side, the hand driven through the cylinder
  "$npy" - "$tmp/out/$1.yaml" "$tmp/$1.flipped.yaml" <<'PY' || fail "could not write the flipped list"
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
d["grasps"] = d["grasps"][:3]
for g in d["grasps"]:
    a = g["motion"]["approach"]
    a["direction"] = [-x for x in a["direction"]]
    a["distance"] = max(a["distance"], 0.08)
yaml.safe_dump(d, open(sys.argv[2], "w"))
PY
  "$npy" "$check" "$tmp/$1.flipped.yaml" --grasps 3 --spacing 0.003 --way-in > "$tmp/$1.flipped.chk" 2>&1 &&
    fail "$1: the re-check saw nothing in hands driven through the object: $(tail -2 "$tmp/$1.flipped.chk")"
  grep -q '^3 of 3 grasps with a motion sink a link' "$tmp/$1.flipped.chk" || fail "$1: flipped: $(tail -3 "$tmp/$1.flipped.chk")"
done
echo "PASS"
