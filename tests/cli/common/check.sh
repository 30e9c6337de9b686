# Sourced by the whole-run tests: a scratch folder removed on exit, check/contains helpers that
# print "ok"/"FAIL" per check and remember any failure in $fail, and sah_job (needs $src).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}
contains() { grep -qF -- "$2" "$1"; }
sah_job() {  # sah_job FILE OBJECT < KEYS: a job of the SAH hand on objects/OBJECT.yaml, workspace cache in $tmp/cache
  { printf 'hand: %s\nobject: %s\ncache_dir: %s\n' "$src/hands/sah/hand.yaml" "$src/objects/$2.yaml" "$tmp/cache"; cat; } >"$1"
}
