#!/usr/bin/env bash
# One array task per job: merges its N parts into OUT/lists/NAME/ (the lists an unsharded run
# writes). Submitted by submit.sh with --dependency=afterok on the shard array.
#SBATCH --job-name=graspgen-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
graspgen=$1 list=$2 shards=$3 out=$4
task=${SLURM_ARRAY_TASK_ID:?not an array task (submit with submit.sh)}
mapfile -t jobs < <(grep -v '^[[:space:]]*$' "$list")
job=${jobs[$task]}
name=$(basename "${job%.*}")
parts=()
for k in $(seq 1 "$shards"); do parts+=("$out/parts/$name/"*".part-$k-of-$shards"); done
exec "$graspgen" merge "$out/lists/$name" "${parts[@]}" --quiet --threads "${SLURM_CPUS_PER_TASK:-1}"
