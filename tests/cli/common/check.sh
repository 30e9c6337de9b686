# Sourced by the whole-run tests: a scratch folder removed on exit, and check/contains helpers
# that print "ok"/"FAIL" per check and remember any failure in $fail.
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; fail=1; fi
}
contains() { grep -qF -- "$2" "$1"; }
