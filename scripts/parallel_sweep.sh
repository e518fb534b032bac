#!/usr/bin/env bash
# Runs a sweep as N shards with GNU parallel on this machine, then merges them.
#   scripts/parallel_sweep.sh CONFIG.yaml OUT.json [N]
# Each shard is one single-threaded `m2m run --shard K/N`; shards resume where they stopped.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
config="$1"; out="$2"; n="${3:-$(nproc)}"
m2m="${M2M:-$root/build/bin/m2m}"
parts="$(dirname "$out")/$(basename "$out" .json).parts"
mkdir -p "$parts"
seq 1 "$n" | parallel --halt now,fail=1 -j "$n" \
  "$m2m" run "$config" --shard {}/"$n" -j 1 --resume --quiet -o "$parts/part{}.json"
"$m2m" merge "$parts"/part*.json -o "$out"
