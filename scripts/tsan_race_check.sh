#!/usr/bin/env bash
# tsan_race_check.sh: shows that the ThreadSanitizer step of scripts/test.sh catches a real race.
# It re-injects, for the length of the check, the race fixed in commit 4076445: every planner
# thread builds its own PlannerData, whose FCL CollisionObject constructors write the shared
# hand geometry's bounding data while the other threads read it in their collision queries.
# (FCL itself is not instrumented, so the injection also writes that bounding data from our code,
# which is what TSan can see.) It then builds the TSan planner test in build-tsan/ (only grasp_planner.cpp recompiles), runs
# the two-thread planner test, restores grasp_planner.cpp (also on failure or Ctrl-C) and rebuilds
# the test. It succeeds when TSan reports a data race with the injection, and fails if the
# injection no longer applies or TSan stays silent.
set -euo pipefail
cd "$(dirname "$0")/.."
planner=lib/graspgen/grasp/grasp_planner.cpp
fixed='PlannerData& d = data[t];'
grep -qF "$fixed" "$planner" || { echo "tsan_race_check.sh: the fixed line is gone from $planner; update the injection" >&2; exit 1; }
backup=$(mktemp)
cp -p "$planner" "$backup"
restore() { cp "$backup" "$planner" && touch "$planner" && rm -f "$backup"; }
trap restore EXIT
text=$(cat "$planner")
# FCL is an uninstrumented Debian library: TSan cannot see its own writes (the constructor's
# computeLocalAABB) or reads, so the injection also does what computeLocalAABB does, writing the
# hand's shared link geometry's aabb_radius from this (instrumented) code in every thread
inject='PlannerData d = makePlannerData(model);  // RACE INJECTED
      for (const auto& L : hand.links) for (const auto& s : L.shapes) { auto& g = *s.geometry; g.aabb_radius = (g.aabb_local.min_ - g.aabb_center).norm(); }'
printf '%s\n' "${text/"$fixed"/$inject}" > "$planner"
grep -n "RACE INJECTED" "$planner" >&2
bash scripts/build.sh tsan grasp_test_planner >/dev/null
log=build-tsan/tsan_race_check.log
set +e
(cd build-tsan && TSAN_OPTIONS="halt_on_error=0" \
   ./tests/grasp_test_planner --gtest_filter='Planner.CylinderGraspsAreValidAndIdenticalForOneAndTwoThreads') >"$log" 2>&1
rc=$?
set -e
restore
trap - EXIT
bash scripts/build.sh tsan grasp_test_planner >/dev/null   # back to the fixed code
races=$(grep -c "WARNING: ThreadSanitizer: data race" "$log" || true)
echo "tsan_race_check.sh: with the race injected: test exit $rc, $races ThreadSanitizer data-race reports (log $log)" >&2
grep -m1 -A14 "WARNING: ThreadSanitizer: data race" "$log" >&2 || true
[ "$races" -gt 0 ] || { echo "tsan_race_check.sh: FAILED, TSan saw no race with the injection" >&2; exit 1; }
echo "tsan_race_check.sh: OK, TSan catches the injected race; $planner restored" >&2
