#!/usr/bin/env bash
# mutants.sh [--fast] [--only ID,ID...] [--min-score PCT] [BUILD_DIR]: mutation testing.
# Applies each mutant of scripts/mutants.txt in turn (an exact text replacement in one source
# file), rebuilds the test executables its ctest regex selects in BUILD_DIR (default build/, an
# existing release build), runs those tests and records killed (a test failed), survived (all
# passed), timeout or build-failed. The file is restored after every mutant (also on an error or
# a signal: trap) and the touched targets are rebuilt at the end, so BUILD_DIR is left as it was.
# Prints a table and the score killed / (killed + survived).
#   --fast       the fixed CI subset below (about 1 minute on 2 cores, 1.5 without ccache)
#   --only       just these ids
#   --min-score  exit 1 below this score in percent (default 90; 100 with --fast)
# Exit 2 when the table has rotted (the find text of any block, run or not, is not in its file
# exactly once) or an id is unknown; nothing is mutated then.
# Environment: MUTANT_TEST_TIMEOUT (s per test, default 120), MUTANT_BUILD_TIMEOUT (s, 900).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
table=scripts/mutants.txt
# four stages (grasp, physics, select, io) in small files with light test executables
fast_ids="physics-shake-summary-unrun,grasp-thin-ties,select-base-ring-angle,io-number-negative-zero"

only="" fast=0 min_score="" build=build
while [ $# -gt 0 ]; do
  case "$1" in
    --fast) fast=1 ;;
    --only) only=$2; shift ;;
    --min-score) min_score=$2; shift ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    -*) echo "mutants.sh: unknown option $1" >&2; exit 2 ;;
    *) build=$1 ;;
  esac
  shift
done
[ "$fast" = 1 ] && only=${only:-$fast_ids}
[ -n "$min_score" ] || { [ "$fast" = 1 ] && min_score=100 || min_score=90; }
test_timeout=${MUTANT_TEST_TIMEOUT:-120}
build_timeout=${MUTANT_BUILD_TIMEOUT:-900}
jobs=$(nproc)

if [ ! -f "$build/CMakeCache.txt" ]; then
  echo "mutants.sh: $build is not a configured build folder; build it first: bash scripts/build.sh release" >&2
  exit 2
fi
build=$(cd "$build" && pwd)
work="$build/mutants"
mkdir -p "$work"
exec 9>"$work/lock"
flock -n 9 || { echo "mutants.sh: another mutants.sh runs on $build" >&2; exit 1; }

# a run killed with SIGKILL left its mutant in place: put the original back first (its targets
# are rebuilt at the end with this run's)
recovered_targets=""
if [ -f "$work/restore" ]; then
  { read -r left; read -r recovered_targets || true; } <"$work/restore"
  echo "mutants.sh: restoring $left, left mutated by an interrupted run"
  cp "$work/original" "$root/$left"
  rm -f "$work/restore"
fi

# the table: one record per selected mutant (fields apart by \x1f), checked before any change
records=$(python3 - "$table" "$only" <<'PY'
import sys
path, only = sys.argv[1], sys.argv[2]
keys = ["id", "file", "find", "replace", "tests", "why"]
blocks, cur = [], {}
for n, line in enumerate(open(path, encoding="utf-8").read().split("\n"), 1):
    if line.startswith("#"):
        continue
    if not line.strip():
        if cur: blocks.append(cur); cur = {}
        continue
    k, sep, v = line.partition(": ")
    if not sep or k not in keys:
        sys.exit(f"{path}:{n}: expected 'KEY: value' with KEY one of {', '.join(keys)}, got {line!r}")
    if k in cur:
        sys.exit(f"{path}:{n}: '{k}' given twice in one block")
    cur[k] = v
    cur.setdefault("_line", n)
if cur: blocks.append(cur)
bad = []
ids = [b.get("id") for b in blocks]
for b in blocks:
    missing = [k for k in keys if k not in b]
    if missing:
        sys.exit(f"{path}:{b['_line']}: block without {', '.join(missing)}")
    if ids.count(b["id"]) > 1:
        sys.exit(f"{path}:{b['_line']}: id {b['id']} given twice")
want = [x for x in only.split(",") if x] if only else ids
unknown = [x for x in want if x not in ids]
if unknown:
    sys.exit(f"{path}: unknown mutant id(s): {', '.join(unknown)}")
for b in blocks:  # every block, also those not run: CI's --fast run sees a rotted table too
    try:
        text = open(b["file"], encoding="utf-8").read()
    except OSError as e:
        bad.append(f"{path}:{b['_line']}: {b['id']}: cannot read {b['file']}: {e.strerror}"); continue
    n = text.count(b["find"])
    if n != 1:
        bad.append(f"{path}:{b['_line']}: {b['id']}: the find text occurs {n} times in {b['file']} (expected once): {b['find']}")
    if b["find"] == b["replace"]:
        bad.append(f"{path}:{b['_line']}: {b['id']}: replace is the find text")
if bad:
    sys.exit("\n".join(bad) + "\nfix these blocks of the table (the code moved), then run again")
for b in blocks:
    if b["id"] in want:
        print("\x1f".join(b[k] for k in keys))
PY
) || exit 2

current=""          # the source file mutated right now (relative to the root)
built_targets=${recovered_targets:+ $recovered_targets}  # every target built with a mutant: rebuilt from the restored sources at the end
restore() {
  if [ -n "$current" ]; then
    cp "$work/original" "$root/$current"
    rm -f "$work/restore"
    current=""
  fi
}
rebuild() {
  [ -n "$built_targets" ] || return 0
  echo "rebuilding the restored targets:$built_targets"
  # shellcheck disable=SC2086
  if ! cmake --build "$build" -j "$jobs" --target $built_targets >"$work/rebuild.log" 2>&1; then
    echo "mutants.sh: rebuilding the restored sources failed (see $work/rebuild.log)" >&2
    return 1
  fi
  built_targets=""
}
on_exit() {
  local rc=$?
  restore
  rebuild || rc=1
  exit $rc
}
trap on_exit EXIT
[ -n "$records" ] || { echo "mutants.sh: no mutant selected" >&2; exit 2; }
trap 'exit 130' INT
trap 'exit 143' TERM

# the executables behind the tests a regex selects: test programs in the build tree by name,
# the command-line tests (tests/cli/*.sh and other scripts) need the apps
targets_of() {
  (cd "$build" && ctest --show-only=json-v1 -R "$1") | python3 -c '
import json, os, sys
build = sys.argv[1]
tests = json.load(sys.stdin).get("tests", [])
out = []
for t in tests:
    cmd = t.get("command") or []
    if not cmd: continue
    exe = os.path.realpath(cmd[0])
    name = os.path.basename(exe) if exe.startswith(build + os.sep) else None
    # a script test needs the apps (and the independent replay, when it is built)
    apps = ["graspgen", "graspselect"] + (["mujoco_replay"] if os.path.exists(os.path.join(build, "bin", "mujoco_replay")) else [])
    for x in ([name] if name else apps):
        if x not in out: out.append(x)
print(" ".join(out))' "$build"
}

# the baseline: every selected test passes on the unmutated code (else each mutant would look
# killed); its targets are built first, so the ctest lists below are current
all_targets="" all_tests=""  # the tests as ctest numbers
add_targets() { for t in $1; do case " $all_targets " in *" $t "*) ;; *) all_targets="$all_targets $t" ;; esac; done; }
while IFS=$'\x1f' read -r -u 3 id file find replace tests why; do
  t=$(targets_of "$tests")
  if [ -z "$t" ]; then
    echo "mutants.sh: $id: the regex '$tests' selects no test in $build" >&2
    exit 2
  fi
  add_targets "$t"
done 3<<<"$records"
echo "baseline: building$all_targets"
t0=$(date +%s)
# shellcheck disable=SC2086
if ! cmake --build "$build" -j "$jobs" --target $all_targets >"$work/baseline.build.log" 2>&1; then
  echo "mutants.sh: the unmutated build fails (see $work/baseline.build.log)" >&2
  exit 1
fi
# by number (after the build: it may add tests): CMake's regular expressions allow only 9 groups,
# too few to join the regexes into one
while IFS=$'\x1f' read -r -u 3 id file find replace tests why; do
  all_tests="$all_tests $( (cd "$build" && ctest -N -R "$tests") | sed -n 's/^ *Test *#\([0-9]*\):.*/\1/p' | tr '\n' ' ')"
done 3<<<"$records"
all_tests=$(tr ' ' '\n' <<<"$all_tests" | sort -nu | grep . | tr '\n' ',')
if ! (cd "$build" && ctest -I "0,0,0,${all_tests%,}" -j "$jobs" --timeout "$test_timeout" --no-tests=error) >"$work/baseline.test.log" 2>&1; then
  echo "mutants.sh: the selected tests fail without any mutant (see $work/baseline.test.log):" >&2
  sed -n '/The following tests FAILED/,$p' "$work/baseline.test.log" >&2
  exit 1
fi
echo "baseline: $(grep -c ' Passed ' "$work/baseline.test.log") tests pass unmutated ($(( $(date +%s) - t0 )) s)"

ids=() statuses=() secs=() notes=()
killed=0 survived=0 other=0
while IFS=$'\x1f' read -r -u 3 id file find replace tests why; do
  t0=$(date +%s)
  targets=$(targets_of "$tests")
  cp "$root/$file" "$work/original"
  printf '%s\n%s\n' "$file" "$targets" >"$work/restore"
  current=$file
  python3 - "$root/$file" "$find" "$replace" <<'PY'
import sys
path, find, replace = sys.argv[1:4]
text = open(path, encoding="utf-8").read()
assert text.count(find) == 1, "find text moved"
open(path, "w", encoding="utf-8").write(text.replace(find, replace))
PY
  for t in $targets; do case " $built_targets " in *" $t "*) ;; *) built_targets="$built_targets $t" ;; esac; done
  status="" note=""
  # shellcheck disable=SC2086
  if ! timeout "$build_timeout" cmake --build "$build" -j "$jobs" --target $targets >"$work/$id.build.log" 2>&1; then
    status=build-failed note="see $work/$id.build.log"
  else
    set +e
    (cd "$build" && ctest -R "$tests" -j "$jobs" --timeout "$test_timeout" --no-tests=error --output-on-failure) >"$work/$id.test.log" 2>&1
    rc=$?
    set -e
    failed=$(sed -n 's/^[[:space:]]*[0-9]* - \([^ ]*\) (\(.*\))$/\1 (\2)/p' "$work/$id.test.log")
    if [ $rc -eq 0 ]; then
      status=survived
    elif [ -n "$failed" ] && ! grep -v '(Timeout)$' <<<"$failed" | grep -q .; then
      status=timeout note=$(head -n1 <<<"$failed")
    elif [ -n "$failed" ]; then
      status=killed note="$(head -n1 <<<"$failed" | sed 's/ (Failed)$//')"
      n=$(wc -l <<<"$failed")
      [ "$n" -gt 1 ] && note="$note +$((n - 1))"
    else
      status=killed note="ctest exit $rc"
    fi
  fi
  restore
  case $status in killed) killed=$((killed + 1)) ;; survived) survived=$((survived + 1)) ;; *) other=$((other + 1)) ;; esac
  ids+=("$id") statuses+=("$status") secs+=("$(( $(date +%s) - t0 ))") notes+=("${note:-$why}")
  printf '%-32s %-12s %4ss  %s\n' "$id" "$status" "${secs[-1]}" "${notes[-1]}"
done 3<<<"$records"

rebuild
echo
printf '%-32s %-12s %5s  %s\n' "mutant" "result" "time" "killed by (or: the bug it stands for)"
for i in "${!ids[@]}"; do printf '%-32s %-12s %4ss  %s\n' "${ids[$i]}" "${statuses[$i]}" "${secs[$i]}" "${notes[$i]}"; done
total=$((killed + survived))
if [ $total -eq 0 ]; then
  echo "score: no mutant was killed or survived ($other timeout or build-failed)"
  exit 1
fi
pct=$((100 * killed / total))
echo "score: $killed / $total killed = $pct % ($other timeout or build-failed, not counted)"
if [ "$pct" -lt "$min_score" ]; then
  echo "mutants.sh: the score is below $min_score %" >&2
  exit 1
fi
