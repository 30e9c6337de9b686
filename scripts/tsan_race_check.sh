#!/usr/bin/env bash
# tsan_race_check.sh: shows that the ThreadSanitizer step of scripts/test.sh catches a real race.
# It copies the source tree to build-race/src, re-injects the race fixed in commit 4076445 (every
# planner thread builds its own FramePlanner, whose FCL CollisionObject constructor writes the
# shared object geometry's bounding data while the other threads read it in their collision
# queries), builds the TSan planner test there and runs the two-thread planner test. It passes
# when TSan reports a data race in the injected copy (and fails if the injection no longer
# applies or TSan stays silent). The clean tree's TSan run is scripts/test.sh's own step.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
dest=$root/build-race/src
rm -rf "$dest"
mkdir -p "$dest"
# the working tree's tracked and new files, without build folders
git ls-files -co --exclude-standard -z | grep -zv '^build' | xargs -0 cp --parents -t "$dest"
planner=$dest/lib/graspgen/grasp/grasp_planner.cpp
fixed='FramePlanner& planner = *planners[t];'
grep -qF "$fixed" "$planner" || { echo "tsan_race_check.sh: the fixed line is gone from grasp_planner.cpp; update the injection" >&2; exit 1; }
sed -i "s|$fixed|FramePlanner planner(object, hand, workspace, options, axis ? \&*axis : nullptr);  // RACE INJECTED|" "$planner"
grep -n "RACE INJECTED" "$planner" >&2
# same layout as the real tree (build-tsan beside lib/), so ccache reuses the unchanged objects
(cd "$dest" && bash scripts/build.sh tsan grasp_test_planner >/dev/null)
log=$root/build-race/tsan.log
set +e
(cd "$dest/build-tsan" && TSAN_OPTIONS="halt_on_error=0 report_signal_unsafe=0" \
   ./tests/grasp_test_planner --gtest_filter='Planner.CylinderGraspsAreValidAndIdenticalForOneAndTwoThreads') >"$log" 2>&1
rc=$?
set -e
races=$(grep -c "WARNING: ThreadSanitizer: data race" "$log" || true)
echo "tsan_race_check.sh: injected race: test exit $rc, $races ThreadSanitizer data-race reports (log $log)" >&2
grep -m1 -A12 "WARNING: ThreadSanitizer: data race" "$log" >&2 || true
[ "$races" -gt 0 ] || { echo "tsan_race_check.sh: FAILED, TSan saw no race in the injected copy" >&2; exit 1; }
echo "tsan_race_check.sh: OK, TSan catches the injected race" >&2
