#!/usr/bin/env bash
# bench_big_mesh.sh [SUBDIVISIONS]: CPU seconds (user + sys, the assimp child included) and peak
# RSS (the larger of graspgen and its assimp child) of `graspgen inspect` and of a small job
# (SAH, 16 surface points x 2 rolls, 1 thread) on an icosphere of 20 x 4^S triangles (S = 8:
# 1,310,720 triangles, radius 5 cm), as binary PLY and binary STL. The hand's workspace spheres are
# computed first on a small object (cached), so the job's figure is the big mesh's own cost.
set -euo pipefail
cd "$(dirname "$0")/.."
sub=${1:-8}
[ -x build/bin/graspgen ] || bash scripts/build.sh release graspgen >/dev/null
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export GRASPGEN_CACHE="$tmp/cache"
for ext in ply stl; do build/bin/graspgen make-object sphere "$tmp/big.$ext" --radius 0.05 --subdivisions "$sub" >/dev/null; done
job() {
  printf '%s\n' "hand: $PWD/hands/sah/hand.yaml" "object: $1" "surface_points: 16" "rolls: 2" "threads: 1" \
    "output: {dir: $tmp/out, name: big, scenes: 0}" > "$tmp/job.yaml"
}
job "$PWD/objects/sphere.yaml"
build/bin/graspgen "$tmp/job.yaml" --quiet >/dev/null   # warms the workspace cache
measure() {  # label, command...
  local label=$1; shift
  /usr/bin/time -f '%U %S %M' -o "$tmp/time" "$@" >/dev/null
  read -r u s m < "$tmp/time"
  printf '%-34s %6.2f s CPU (user %.2f + sys %.2f), peak RSS %4d MB\n' "$label" "$(awk "BEGIN{print $u + $s}")" "$u" "$s" $((m / 1024))
}
echo "icosphere, $(head -c 400 "$tmp/big.ply" | grep -a 'element face' | awk '{print $3}') triangles; machine: $(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg)"
for ext in ply stl; do
  measure "inspect big.$ext" build/bin/graspgen inspect "$tmp/big.$ext"
  job "$tmp/big.$ext"
  measure "job (16 x 2 frames) big.$ext" build/bin/graspgen "$tmp/job.yaml" --quiet
done
