#!/usr/bin/env bash
# ECBS's high-level heuristics side by side (issue 25, part 2): scripts/pbs_side_by_side.sh with
# the planners ecbs-target (heuristic none, the default), ecbs-dg and ecbs-wdg, all with target
# reasoning on (the default), and the public EECBS driver too when $EECBS names its binary; same
# CSV rows, instances and CPU times as that script.
#   scripts/ecbs_heuristic_runs.sh M2M INST_DIR OUT.csv SECONDS COUNT CLASS...
# VARIANTS (environment, a comma list of none, dg, wdg; "-" for none of them) runs only those.
set -euo pipefail
m2m=$1 dir=$2 out=$3 secs=$4 count=$5
shift 5
planners=
for v in none dg wdg; do
  if [ -z "${VARIANTS:-}" ] || [[ ",$VARIANTS," == *",$v,"* ]]; then
    case $v in none) p=ecbs-target ;; *) p=ecbs-$v ;; esac
    planners+=${planners:+,}$p
  fi
done
if [ -n "${EECBS:-}" ]; then planners+=${planners:+,}eecbs; fi
exec "$(dirname "${BASH_SOURCE[0]}")/pbs_side_by_side.sh" "$m2m" - "$dir" "$out" "$secs" "$count" \
  "$planners" "$@"
