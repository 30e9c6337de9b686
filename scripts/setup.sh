#!/usr/bin/env bash
# Installs what graspgen needs on Debian (bookworm) with apt-get; does nothing when all is there.
set -euo pipefail
PKGS=(build-essential cmake pkg-config git libgtest-dev
      libeigen3-dev libassimp-dev libfcl-dev libccd-dev liburdfdom-dev coinor-libipopt-dev
      libyaml-cpp-dev libqhull-dev libglpk-dev libcli11-dev nlohmann-json3-dev
      glmark2-data libchealpix-dev clang libclang-rt-dev libbullet-dev
      jq slurm-wlm munge
      pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-yaml python3-jsonschema
      libmeshoptimizer-dev
      libmujoco-dev)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
