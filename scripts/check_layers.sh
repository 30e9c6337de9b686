#!/usr/bin/env bash
# check_layers.sh [SOURCE_DIR]: fails (exit 1) when a file of lib/graspgen/<layer>/ includes a header of a
# layer above it. The order is written here once, lowest first; a layer may include its own and
# those below. grasp and physics need nothing of each other (the job runs both), and select
# reads a grasp list (io) and models (mesh, hand), not the planner; the linear order below keeps
# each below the job, the only layer that runs a whole job.
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
layers=(core io mesh kinematics statics hand collision grasp physics select job)
rank() { local i; for i in "${!layers[@]}"; do [ "${layers[$i]}" = "$1" ] && { echo "$i"; return; }; done; echo -1; }
bad=0
for dir in "$root"/lib/graspgen/*/; do
  layer=$(basename "$dir")
  own=$(rank "$layer")
  if [ "$own" -lt 0 ]; then
    echo "check_layers: lib/graspgen/$layer/ is no layer: add it to the order in scripts/check_layers.sh" >&2
    bad=1
    continue
  fi
  while IFS=: read -r file line text; do
    inc=$(sed -E 's@.*#include "graspgen/([a-z_]+)/.*@\1@' <<<"$text")
    r=$(rank "$inc")
    if [ "$r" -lt 0 ] || [ "$r" -gt "$own" ]; then
      echo "check_layers: ${file#"$root"/}:$line: $layer includes graspgen/$inc/, a layer above it (${layers[*]})" >&2
      bad=1
    fi
  done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include "graspgen/[a-z_]+/' "$dir" || true)
done
[ "$bad" -eq 0 ] && echo "check_layers: no include runs up the layers (${layers[*]})"
exit "$bad"
