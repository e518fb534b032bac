#!/usr/bin/env bash
# A sweep as a Slurm job array, one shard per array task, and a dependent merge job.
#   scripts/slurm/sweep.sbatch CONFIG.yaml OUT.json N
# (run it as a plain script: it submits the array and the merge with sbatch.)
# Pass --wait as a 4th argument to block until the merge is done.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
config="$(realpath "$1")"; out="$(realpath -m "$2")"; n="$3"; wait_flag="${4:-}"
m2m="${M2M:-$root/build/bin/m2m}"
parts="$(dirname "$out")/$(basename "$out" .json).parts"
mkdir -p "$parts"
array=$(sbatch --parsable --array=1-"$n" --cpus-per-task=1 --job-name=m2m-sweep \
  --output="$parts/slurm-%A_%a.log" \
  --wrap="\"$m2m\" run \"$config\" --shard \${SLURM_ARRAY_TASK_ID}/$n -j 1 --resume --quiet -o \"$parts/part\${SLURM_ARRAY_TASK_ID}.json\"")
# A failed shard makes afterok unsatisfiable: cancel the merge rather than leave it pending forever
# (and --wait with it). sbatch --wait exits 0 for a cancelled job, so check that the merge wrote.
if [[ -n "$wait_flag" ]]; then rm -f "$out"; fi
sbatch --parsable ${wait_flag} --kill-on-invalid-dep=yes --dependency=afterok:"$array" \
  --job-name=m2m-merge --output="$parts/slurm-merge.log" \
  --wrap="\"$m2m\" merge \"$parts\"/part*.json -o \"$out\"" >/dev/null
if [[ -n "$wait_flag" && ! -f "$out" ]]; then
  echo "a shard failed and its merge was cancelled; see $parts/slurm-*.log" >&2
  exit 1
fi
echo "submitted array $array ($n shards) and its merge into $out"
