#!/usr/bin/env bash
# Side by side with the public PBS (issue 11): runs `m2m plan` with each PBS low level and the
# public PBS (Jiaoyang-Li/PBS, built outside the repo) on the same instances, interleaved, and
# appends one CSV row per run: class,instance,planner,success,seconds,soc.
#   scripts/pbs_side_by_side.sh M2M REF_PBS INST_DIR OUT.csv SECONDS COUNT PLANNERS CLASS...
# CLASS is MAP_STEM-N with INST_DIR/MAP_STEM.map and INST_DIR/MAP_STEM-N-i.scen from `m2m scen`;
# PLANNERS is a comma list of sipp, astar, ref. Ours runs on the .map file written by `m2m scen`
# as layout / map spec (the public PBS reads INST_DIR/MAP_STEM.map, the same cells).
# Times are CPU times, so that a loaded machine does not skew the ratio: ours = m2m plan's
# cpu_ms, the plan call's (lazy distance rows included); the public PBS = its own reported runtime
# (clock(), its heuristics excluded).
set -euo pipefail
m2m=$1 ref=$2 dir=$3 out=$4 secs=$5 count=$6 planners=$7
shift 7
[ -f "$out" ] || echo "class,instance,planner,success,seconds,soc" >"$out"
for cls in "$@"; do
  stem=${cls%-*} n=${cls##*-}
  spec=$stem
  case $stem in rhcr_kiva) spec=/work/shared/data/maps/rhcr_kiva.map ;; esac
  for i in $(seq 1 "$count"); do
    scen=$dir/$cls-$i.scen
    for p in ${planners//,/ }; do
      if [ "$p" = ref ]; then
        line=$(cd "$dir" && timeout $((secs + 30)) "$ref" -m "$stem.map" -a "$scen" -k "$n" \
          -t "$secs" 2>/dev/null | grep -E "Succeed|Timeout|No solutions|Nodesout" || true)
        rest=${line#*: }
        IFS=, read -r status soc t _ <<<"$rest"
        ok=0
        [ "$status" = Succeed ] && ok=1
        [ $ok = 1 ] || soc=
        echo "$cls,$i,ref,$ok,$t,$soc" >>"$out"
      else
        line=$(timeout $((secs + 30)) "$m2m" plan "$spec" "$scen" -t "$secs" \
          -p "{low_level: $p}" 2>/dev/null || true)
        ok=$(sed -n 's/.*success=\([01]\).*/\1/p' <<<"$line")
        ms=$(sed -n 's/.*cpu_ms=\([0-9.e+-]*\).*/\1/p' <<<"$line")
        soc=$(sed -n 's/.*soc=\([0-9]*\).*/\1/p' <<<"$line")
        echo "$cls,$i,$p,${ok:-0},$(awk "BEGIN{print ${ms:-0}/1000}"),$soc" >>"$out"
      fi
      tail -1 "$out"
    done
  done
done
