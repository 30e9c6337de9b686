#!/usr/bin/env bash
# End-to-end test of the two-step use: graspgen writes a grasp list for the mug with the SAH,
# graspselect picks reachable, collision-free grasps for the UR5 + SAH on the shipped table scene.
# Checks: exit codes (0 with solutions, 0 with "no solution" explained, 2 for bad input), every
# output written into --out, the same bytes for 1 and 2 threads, bad inputs named in the message.
# usage: bash select.sh BIN_DIR SOURCE_DIR
set -u
gen="$1/graspgen"
sel="$1/graspselect"
src=$(cd "$2" && pwd)
source "$(dirname "$0")/common/check.sh"

# 1. a small graspgen job on the shipped mug
cat >"$tmp/job.yaml" <<JOB
hand: $src/hands/sah/hand.yaml
object: $src/objects/mug.yaml
frames: grid
positions: 27
orientations: 72
# the paper's ranking and no quality floor: the list this test was written against
ranking: paper
min_epsilon: 0
seed: 1
threads: 2
output:
  dir: $tmp/gen
  name: mug_sah
JOB
"$gen" "$tmp/job.yaml" --quiet >"$tmp/gen.out" 2>"$tmp/gen.err"
check "graspgen exit 0" test $? -eq 0
list="$tmp/gen/mug_sah.yaml"
check "graspgen wrote the list" test -f "$list"
n_grasps=$(grep -c "^  - rank:" "$list" 2>/dev/null || true)
echo "     graspgen wrote ${n_grasps:-0} grasps"
# the selection checks below need grasps: a planner change that finds none must fail here, not
# skip them silently
check "precondition: graspgen found grasps on the mug (${n_grasps:-0})" test "${n_grasps:-0}" -gt 0

# 2. the shipped selection file, pointed at that list, with every output in --out
sed "s#^grasps: .*#grasps: $list#; s#^robot: .*#robot: $src/config/robots/ur5_sah.yaml#; s#^scene: .*#scene: $src/config/scenes/mug_table.yaml#" \
  "$src/config/mug_select.yaml" >"$tmp/select.yaml"
"$sel" "$tmp/select.yaml" --threads 1 --out "$tmp/one" >"$tmp/one.out" 2>"$tmp/one.err"
check "graspselect exit 0" test $? -eq 0
for f in mug_ur5_sah.yaml mug_ur5_sah.csv mug_ur5_sah.summary.json; do
  check "wrote $f" test -f "$tmp/one/$f"
done
if [ "${n_grasps:-0}" -gt 0 ]; then
  check "found a solution" contains "$tmp/one/mug_ur5_sah.summary.json" "solution(s) found"
  check "wrote the scene PLY" test -f "$tmp/one/mug_ur5_sah.scene.ply"
  check "solutions name the arm joints" contains "$tmp/one/mug_ur5_sah.csv" "shoulder_pan_joint"
else
  check "empty list explained" contains "$tmp/one.err" "no solution"
fi

# 3. the same bytes with 2 threads
"$sel" "$tmp/select.yaml" --threads 2 --out "$tmp/two" --quiet >"$tmp/two.out" 2>"$tmp/two.err"
check "2 threads exit 0" test $? -eq 0
check "1 and 2 threads: same YAML" cmp -s "$tmp/one/mug_ur5_sah.yaml" "$tmp/two/mug_ur5_sah.yaml"
check "1 and 2 threads: same CSV" cmp -s "$tmp/one/mug_ur5_sah.csv" "$tmp/two/mug_ur5_sah.csv"

# 4. a single base pose with a random yaw (often facing away): exit 0 either way, and the
#    summary is written (with the reasons when nothing was found)
sed "s#^base_samples: .*#base_samples: 1#; s#^  yaw: .*#  yaw: random#; s#^  yaw_jitter_deg: .*##" "$tmp/select.yaml" >"$tmp/one_base.yaml"
"$sel" "$tmp/one_base.yaml" --seed 5 --out "$tmp/one_base" >"$tmp/ob.out" 2>"$tmp/ob.err"
check "one random base: exit 0" test $? -eq 0
check "one random base: summary written" test -f "$tmp/one_base/mug_ur5_sah.summary.json"

# 5. bad input: exit 2 and a message naming the problem
"$sel" "$tmp/nothing.yaml" >"$tmp/b1.out" 2>"$tmp/b1.err"
check "missing selection: exit 2" test $? -eq 2
check "missing selection: named" contains "$tmp/b1.err" "nothing.yaml"
sed "s#^seed: .*#seed: 1\nsolution: 3#" "$tmp/select.yaml" >"$tmp/bad_key.yaml"
"$sel" "$tmp/bad_key.yaml" --out "$tmp/bad" >"$tmp/b2.out" 2>"$tmp/b2.err"
check "unknown key: exit 2" test $? -eq 2
check "unknown key: named with its line" contains "$tmp/b2.err" "key 'solution'"
sed "s#^  outer_radius: .*#  outer_radius: 0.4#" "$tmp/select.yaml" >"$tmp/bad_ring.yaml"
"$sel" "$tmp/bad_ring.yaml" --out "$tmp/bad" >"$tmp/b3.out" 2>"$tmp/b3.err"
check "inner > outer radius: exit 2" test $? -eq 2
sed "s#^  inner_radius: .*#  inner_radius: 6.0#; s#^  outer_radius: .*#  outer_radius: 7.0#" "$tmp/select.yaml" >"$tmp/far.yaml"
"$sel" "$tmp/far.yaml" --out "$tmp/bad" >"$tmp/b4.out" 2>"$tmp/b4.err"
check "ring out of reach: exit 2" test $? -eq 2
check "ring out of reach: said so" contains "$tmp/b4.err" "out of reach from every ring pose"
if [ -f "$list" ]; then
  sed "s#digest: \"[0-9a-f]*\"#digest: \"0000000000000000\"#" "$list" >"$tmp/other_hand.yaml"
  sed "s#^grasps: .*#grasps: $tmp/other_hand.yaml#" "$tmp/select.yaml" >"$tmp/other.yaml"
  "$sel" "$tmp/other.yaml" --out "$tmp/bad" >"$tmp/b5.out" 2>"$tmp/b5.err"
  check "list for another hand: exit 2" test $? -eq 2
  check "list for another hand: digest named" contains "$tmp/b5.err" "digest"
fi
"$sel" "$tmp/select.yaml" --threads -3 >"$tmp/b6.out" 2>"$tmp/b6.err"
check "bad --threads: exit 2" test $? -eq 2

if [ $fail -ne 0 ]; then
  echo "--- graspgen stderr"; cat "$tmp/gen.err"
  echo "--- graspselect stderr"; cat "$tmp/one.err"
fi
exit $fail
