#!/usr/bin/env bash
# Plans every job of a list on a Slurm cluster, each split into SHARDS shards, then merges them.
#   bash scripts/slurm/submit.sh JOB_LIST SHARDS OUT [sbatch options...]
# JOB_LIST: one graspgen job file per line (absolute paths, unique file stems); OUT: a folder
# every node sees (parts in OUT/parts/NAME/, lists in OUT/lists/NAME/, Slurm logs in OUT/logs/).
# The sbatch options (e.g. --partition=cpu --account=lab --cpus-per-task=4 --time=2:00:00) go to
# both steps. Prints the two job ids (shards, merge). GRASPGEN: the graspgen binary (default:
# build/bin/graspgen of this checkout). Exit 2 on bad input, non-zero when sbatch fails.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: submit.sh JOB_LIST SHARDS OUT [sbatch options...]" >&2; exit 2; }
list=$(realpath "$1") shards=$2 out=$(realpath -m "$3"); shift 3
here=$(cd "$(dirname "$0")" && pwd)
graspgen=$(realpath "${GRASPGEN:-$here/../../build/bin/graspgen}")
[ -x "$graspgen" ] || { echo "submit.sh: error: no graspgen at $graspgen (fix: build it or set GRASPGEN)" >&2; exit 2; }
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: error: SHARDS must be a whole number >= 1, got '$shards'" >&2; exit 2; }
mapfile -t jobs < <(grep -v '^[[:space:]]*$' "$list")
[ ${#jobs[@]} -gt 0 ] || { echo "submit.sh: error: $list lists no job" >&2; exit 2; }
for j in "${jobs[@]}"; do
  [ -f "$j" ] || { echo "submit.sh: error: $list: no job file '$j'" >&2; exit 2; }
  [[ "$j" = /* ]] || { echo "submit.sh: error: $list: '$j' is not an absolute path (the nodes resolve it)" >&2; exit 2; }
done
dups=$(for j in "${jobs[@]}"; do basename "${j%.*}"; done | sort | uniq -d)
[ -z "$dups" ] || { echo "submit.sh: error: $list: job file stems must be unique: $dups" >&2; exit 2; }
tasks=$((${#jobs[@]} * shards))
# the cluster's array size limit (MaxArraySize: task ids 0..MaxArraySize-1)
max=$(scontrol show config 2>/dev/null | awk '$1 == "MaxArraySize" { print $3 }')
if [ -n "$max" ] && [ "$tasks" -gt "$max" ]; then
  echo "submit.sh: error: $tasks array tasks exceed MaxArraySize=$max (fix: fewer shards, or split $list)" >&2; exit 2
fi
mkdir -p "$out/logs"
shard_id=$(sbatch --parsable --array=0-$((tasks - 1)) --output="$out/logs/shard-%A_%a.out" "$@" \
  "$here/array.sbatch" "$graspgen" "$list" "$shards" "$out") || { echo "submit.sh: error: sbatch of the shard array failed" >&2; exit 1; }
shard_id=${shard_id%%;*}
merge_id=$(sbatch --parsable --array=0-$((${#jobs[@]} - 1)) --dependency=afterok:"$shard_id" --kill-on-invalid-dep=yes \
  --output="$out/logs/merge-%A_%a.out" "$@" "$here/merge.sbatch" "$graspgen" "$list" "$shards" "$out") ||
  { echo "submit.sh: error: sbatch of the merge step failed (cancelling $shard_id)" >&2; scancel "$shard_id" || true; exit 1; }
merge_id=${merge_id%%;*}
echo "$shard_id $merge_id"
