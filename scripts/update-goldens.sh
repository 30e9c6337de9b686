#!/usr/bin/env bash
# Regenerates the golden grasp lists tests/golden/*.csv from tests/golden/jobs/*.yaml.
# Run it on purpose, after a change that is meant to change the grasps; review the diff.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh release >/dev/null
tmp=$(mktemp -d)
for job in tests/golden/jobs/*.yaml; do
  name=$(basename "$job" .yaml)
  build/bin/graspgen "$job" --out "$tmp" --quiet >/dev/null
  cp "$tmp/$name.csv" "tests/golden/$name.csv"
  echo "tests/golden/$name.csv: $(($(wc -l < "tests/golden/$name.csv") - 1)) grasps"
done
rm -rf "$tmp"
