#!/usr/bin/env bash
# The shipped hands re-expressed as public descriptions give them (collision geometry as STL and
# as Z_UP COLLADA meshes, tests/cli/common/meshify_urdf.py) plan as the primitives do: boxes are
# exact as meshes, so the Allegro's fingertip list is the same list; every shape as a mesh
# (cylinders and spheres inscribed) gives link-contact lists that verify whole, near the
# primitives' counts. Before mesh links met an OBBRSS tree of the object, FCL answered every
# mesh-object pair with 0 contacts.
# usage: mesh_links.sh BIN_DIR SOURCE_DIR
set -uo pipefail
bin=$(cd "$1" && pwd); src=$(cd "$2" && pwd)
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export GRASPGEN_CACHE="$tmp/cache"
py=$(command -v python3) || fail "python3 is needed (scripts/setup.sh installs it)"

job() {  # job HAND CONTACTS OUT
  printf '%s\n' "hand: $1" "object: $src/objects/mug.yaml" "frames: surface" "surface_points: 60" "rolls: 8" \
    "ranking: paper" "min_epsilon: 0" "seed: 3" "threads: 2" "contacts: $2" "output:" "  dir: $3" "  name: mug" \
    "  formats: [yaml]" "  scenes: 0" > "$3.yaml"
  "$bin/graspgen" "$3.yaml" --quiet > /dev/null 2> "$3.err" || fail "run $3: $(cat "$3.err")"
  grep -q "not supported" "$3.err" && fail "run $3: FCL met an unsupported pair: $(grep -m1 'not supported' "$3.err")"
}
written() { sed -nE 's/.*"written": ([0-9]+).*/\1/p' "$1/mug.summary.json"; }

# boxes as meshes: the same list, byte for byte
for fmt in stl dae; do
  mkdir -p "$tmp/allegro_$fmt"
  n=$("$py" "$src/tests/cli/common/meshify_urdf.py" "$src/hands/allegro/allegro.urdf" "$tmp/allegro_$fmt" "$fmt" box) || fail "meshify"
  [ "$n" -ge 5 ] || fail "allegro: expected >= 5 boxes as $fmt meshes, got $n"
  cp "$src/hands/allegro/hand.yaml" "$tmp/allegro_$fmt/"
  job "$tmp/allegro_$fmt/hand.yaml" fingertips "$tmp/o_allegro_$fmt"
done
job "$src/hands/allegro/hand.yaml" fingertips "$tmp/o_allegro_prim"
[ "$(written "$tmp/o_allegro_prim")" -gt 20 ] || fail "allegro primitives: too few grasps to compare"
for fmt in stl dae; do
  "$bin/graspgen" compare "$tmp/o_allegro_prim/mug.yaml" "$tmp/o_allegro_$fmt/mug.yaml" > "$tmp/cmp_$fmt" ||
    fail "allegro, boxes as $fmt: not the primitives' list: $(head -5 "$tmp/cmp_$fmt")"
done

# every shape as a Z_UP COLLADA mesh, link contacts: every written grasp verifies, and the count
# is the primitives' within 20 %
for hand in sah allegro; do
  mkdir -p "$tmp/${hand}_all"
  "$py" "$src/tests/cli/common/meshify_urdf.py" "$src/hands/$hand/$hand.urdf" "$tmp/${hand}_all" dae box,cylinder,sphere > /dev/null || fail "meshify $hand"
  cp "$src/hands/$hand/hand.yaml" "$tmp/${hand}_all/"
  job "$src/hands/$hand/hand.yaml" links "$tmp/o_${hand}_prim_links"
  job "$tmp/${hand}_all/hand.yaml" links "$tmp/o_${hand}_all_links"
  "$bin/graspgen" verify "$tmp/o_${hand}_all_links/mug.yaml" > "$tmp/v_$hand" 2>&1 || fail "$hand meshes: verify: $(head -5 "$tmp/v_$hand")"
  p=$(written "$tmp/o_${hand}_prim_links"); m=$(written "$tmp/o_${hand}_all_links")
  [ "$p" -ge 10 ] || fail "$hand primitives: only $p link grasps"
  awk -v p="$p" -v m="$m" 'BEGIN { exit !(m >= 0.8 * p && m <= 1.2 * p) }' || fail "$hand: $m grasps with mesh links, $p with primitives"
done
# a links list is checked on the links' own shapes: hand.yaml fingertip spheres 1.5 mm larger
# than the tips (as a sphere that holds a mesh tip sticks out of its pad, hand-init's on public
# hands) change no verdict; verify once failed every such grasp ("fingertip sinks")
mkdir -p "$tmp/sah_fat"
cp -r "$tmp/sah_all/." "$tmp/sah_fat/"
sed -E 's/tip_radius: 0\.013/tip_radius: 0.0145/' "$src/hands/sah/hand.yaml" > "$tmp/sah_fat/hand.yaml"
cmp -s "$src/hands/sah/hand.yaml" "$tmp/sah_fat/hand.yaml" && fail "sah_fat: no tip_radius changed"
job "$tmp/sah_fat/hand.yaml" links "$tmp/o_sah_fat"
[ "$(written "$tmp/o_sah_fat")" -ge 10 ] || fail "sah, larger tip spheres: only $(written "$tmp/o_sah_fat") link grasps"
"$bin/graspgen" verify "$tmp/o_sah_fat/mug.yaml" > "$tmp/v_fat" 2>&1 || fail "sah, larger tip spheres: verify: $(head -5 "$tmp/v_fat")"
# the independent re-check (tests/cli/common/penetration_check.py: its own URDF reader, forward
# kinematics and brute-force inside test and distances, numpy): no link of the best grasps of the
# mesh hand lies deeper than 1 mm in the mug; and it does see a hand pushed 15 mm into a cylinder
npy=/usr/bin/python3; [ -x "$npy" ] || npy=$py
"$npy" "$src/tests/cli/common/penetration_check.py" "$tmp/o_sah_all_links/mug.yaml" --grasps 3 --spacing 0.003 > "$tmp/pen_sah" ||
  fail "sah mesh links: a link deeper than 1 mm: $(cat "$tmp/pen_sah")"
printf '%s\n' "hand: $src/hands/allegro/hand.yaml" "object: $src/objects/cylinder.yaml" "frames: surface" "surface_points: 30" "rolls: 4" \
  "contacts: links" "min_epsilon: 0" "output:" "  dir: $tmp/o_cyl" "  name: cyl" "  formats: [yaml]" "  scenes: 0" > "$tmp/cyl.yaml"
"$bin/graspgen" "$tmp/cyl.yaml" --quiet > /dev/null 2>&1 || fail "allegro cylinder run"
"$npy" "$src/tests/cli/common/penetration_check.py" "$tmp/o_cyl/cyl.yaml" --grasps 2 --spacing 0.003 --self > "$tmp/pen_cyl" ||
  fail "allegro on the cylinder: $(cat "$tmp/pen_cyl")"
grep -q '^0 of 2 grasps with a link deeper' "$tmp/pen_cyl" || fail "the self re-check did not run: $(tail -2 "$tmp/pen_cyl")"
# the self re-check sees links inside another: the same grasps with a palm box grown to 20 cm
mkdir -p "$tmp/allegro_big"
cp "$src/hands/allegro/hand.yaml" "$tmp/allegro_big/"
sed 's#<box size="0.0408 0.113 0.095"/>#<box size="0.2 0.2 0.2"/>#' "$src/hands/allegro/allegro.urdf" > "$tmp/allegro_big/allegro.urdf"
cmp -s "$src/hands/allegro/allegro.urdf" "$tmp/allegro_big/allegro.urdf" && fail "allegro_big: the palm box was not grown"
sed "s#urdf: \"[^\"]*allegro.urdf\"#urdf: \"$tmp/allegro_big/allegro.urdf\"#" "$tmp/o_cyl/cyl.yaml" > "$tmp/big.yaml"
grep -q allegro_big "$tmp/big.yaml" || fail "big.yaml: the list's urdf was not replaced"
"$npy" "$src/tests/cli/common/penetration_check.py" "$tmp/big.yaml" --grasps 2 --spacing 0.003 --self > "$tmp/pen_big"
grep -q '^2 of 2 grasps with a link deeper' "$tmp/pen_big" || fail "the self re-check missed fingers inside a 20 cm palm: $(tail -3 "$tmp/pen_big")"
"$npy" - "$tmp/o_cyl/cyl.yaml" "$tmp/pushed.yaml" <<'PY' || fail "could not write the pushed list"
import sys, yaml
d = yaml.safe_load(open(sys.argv[1]))
d["grasps"] = d["grasps"][:2]
for g in d["grasps"]:
    p = g["palm_position"]
    n = sum(x * x for x in p) ** 0.5
    g["palm_position"] = [x - 0.015 * x / n for x in p]
yaml.safe_dump(d, open(sys.argv[2], "w"))
PY
"$npy" "$src/tests/cli/common/penetration_check.py" "$tmp/pushed.yaml" --grasps 2 --spacing 0.003 > "$tmp/pen_pushed" &&
  fail "the re-check saw nothing in a hand pushed 15 mm into the cylinder: $(cat "$tmp/pen_pushed")"
echo "PASS"
