#!/usr/bin/env bash
# Installs what is missing, builds, and runs the default job (SAH hand on the mug), then
# graspselect on its list (UR5 + SAH, the mug on a table).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh release graspgen graspselect
build/bin/graspgen config/default.yaml
if [ -f config/mug_select.yaml ] && [ -x build/bin/graspselect ]; then
  build/bin/graspselect config/mug_select.yaml
fi
