#!/usr/bin/env bash
# Side by side with the public solvers (issue 11): runs `m2m plan` (PBS with each low level, ecbs,
# pp) and the public PBS / EECBS (Jiaoyang-Li/PBS and Jiaoyang-Li/EECBS, built outside the repo)
# on the same instances, interleaved, and appends one CSV row per run:
# class,instance,planner,success,seconds,soc,lower_bound,nodes.
#   scripts/pbs_side_by_side.sh M2M REF_PBS INST_DIR OUT.csv SECONDS COUNT PLANNERS CLASS...
# CLASS is MAP_STEM-N with INST_DIR/MAP_STEM.map and INST_DIR/MAP_STEM-N-i.scen from `m2m scen`;
# PLANNERS is a comma list of sipp, astar (our PBS and its low level), ecbs, pp (our planners at
# their defaults; ecbs w = 1.2, aisle reasoning on); ecbs-noaisle: ecbs with aisle reasoning off
# (the planner's default before 2026-12-25, the `ecbs` rows of older tables); ecbs-none,
# ecbs-target, ecbs-corridor, ecbs-both: ecbs with those of its target / corridor reasoning
# switches on and aisle reasoning off; ecbs-dg, ecbs-wdg: ecbs with that high-level heuristic,
# target reasoning on, aisle reasoning off; ecbs-aisle: aisle reasoning on beside target
# reasoning, ecbs-aisle-only: aisle reasoning alone, ecbs-aisle-wdg: aisle reasoning and the WDG
# heuristic; ecbs-rect: rectangle reasoning on beside target reasoning, aisle reasoning off,
# ecbs-aisle-rect: aisle and rectangle reasoning, ecbs-aisle-rect-wdg: both and the WDG
# heuristic; ref (the public PBS, REF_PBS) and eecbs (the public EECBS driver, the binary in
# $EECBS, its defaults: w = 1.2). Ours runs on the .map file written by `m2m scen`
# as layout / map spec (the public solvers read INST_DIR/MAP_STEM.map, the same cells).
# Times are CPU times, so that a loaded machine does not skew the ratio: ours = m2m plan's
# cpu_ms, the plan call's (lazy distance rows included); the public solvers = their own reported
# runtime (clock(), their heuristics / preprocessing excluded). lower_bound: ecbs and eecbs only;
# nodes: high-level nodes expanded (ours and eecbs). ECBS_W (environment) sets w for every ecbs*
# planner of ours (default: the planner's, 1.2); the public EECBS keeps 1.2.
set -euo pipefail
m2m=$1 ref=$2 dir=$3 out=$4 secs=$5 count=$6 planners=$7
shift 7
[ -f "$out" ] || echo "class,instance,planner,success,seconds,soc,lower_bound,nodes" >"$out"
for cls in "$@"; do
  stem=${cls%-*} n=${cls##*-}
  spec=$stem
  case $stem in rhcr_kiva) spec='$M2M_DATA_DIR/maps/rhcr_kiva.map' ;; esac  # m2m expands it
  for i in $(seq 1 "$count"); do
    scen=$dir/$cls-$i.scen
    for p in ${planners//,/ }; do
      lb= nodes=
      if [ "$p" = ref ]; then
        line=$(cd "$dir" && timeout $((secs + 30)) "$ref" -m "$stem.map" -a "$scen" -k "$n" \
          -t "$secs" 2>/dev/null | grep -E "Succeed|Timeout|No solutions|Nodesout" || true)
        rest=${line#*: }
        IFS=, read -r status soc t _ <<<"$rest"
        ok=0
        [ "$status" = Succeed ] && ok=1
        [ $ok = 1 ] || soc=
      elif [ "$p" = eecbs ]; then
        stats=$(mktemp)
        rm -f "$stats"
        (cd "$dir" && timeout $((secs + 30)) "$EECBS" -m "$stem.map" -a "$scen" -k "$n" \
          -t "$secs" --suboptimality=1.2 -s 0 -o "$stats" >/dev/null 2>&1) || true
        # Its stats row: runtime, 4 counters, solution cost (< 0 when unsolved), min f value, ...
        IFS=, read -r t nodes _ _ _ soc lb _ < <(sed -n 2p "$stats" 2>/dev/null) || true
        rm -f "$stats"
        ok=0
        [ -n "${soc:-}" ] && [ "${soc%%.*}" -ge 0 ] && ok=1
        [ $ok = 1 ] || soc= lb=
      else
        case $p in
          sipp | astar) args=(-p "{low_level: $p}") ;;
          ecbs-none) args=(--planner ecbs -p "{target_reasoning: false, corridor_reasoning: false, aisle_reasoning: false}") ;;
          ecbs-target) args=(--planner ecbs -p "{target_reasoning: true, corridor_reasoning: false, aisle_reasoning: false}") ;;
          ecbs-corridor) args=(--planner ecbs -p "{target_reasoning: false, corridor_reasoning: true, aisle_reasoning: false}") ;;
          ecbs-both) args=(--planner ecbs -p "{target_reasoning: true, corridor_reasoning: true, aisle_reasoning: false}") ;;
          ecbs-dg | ecbs-wdg) args=(--planner ecbs -p "{heuristic: ${p#ecbs-}, aisle_reasoning: false}") ;;
          ecbs-aisle) args=(--planner ecbs -p "{aisle_reasoning: true}") ;;
          ecbs-noaisle) args=(--planner ecbs -p "{aisle_reasoning: false}") ;;
          ecbs-aisle-only) args=(--planner ecbs -p "{target_reasoning: false, aisle_reasoning: true}") ;;
          ecbs-aisle-wdg) args=(--planner ecbs -p "{aisle_reasoning: true, heuristic: wdg}") ;;
          ecbs-rect) args=(--planner ecbs -p "{aisle_reasoning: false, rectangle_reasoning: true}") ;;
          ecbs-aisle-rect) args=(--planner ecbs -p "{aisle_reasoning: true, rectangle_reasoning: true}") ;;
          ecbs-aisle-rect-wdg) args=(--planner ecbs -p "{aisle_reasoning: true, rectangle_reasoning: true, heuristic: wdg}") ;;
          *) args=(--planner "$p") ;;
        esac
        if [[ $p == ecbs* && -n ${ECBS_W:-} ]]; then  # ECBS_W (environment): ecbs's w
          if [ ${#args[@]} = 4 ]; then args[3]="{w: $ECBS_W, ${args[3]#\{}"; else args+=(-p "{w: $ECBS_W}"); fi
        fi
        line=$(timeout $((secs + 30)) "$m2m" plan "$spec" "$scen" -t "$secs" "${args[@]}" \
          2>/dev/null || true)
        ok=$(sed -n 's/.*success=\([01]\).*/\1/p' <<<"$line")
        ms=$(sed -n 's/.*cpu_ms=\([0-9.e+-]*\).*/\1/p' <<<"$line")
        soc=$(sed -n 's/.*soc=\([0-9]*\).*/\1/p' <<<"$line")
        lb=$(sed -n 's/.*lower_bound=\([0-9]*\).*/\1/p' <<<"$line")
        nodes=$(sed -n 's/.* nodes=\([0-9]*\).*/\1/p' <<<"$line")
        t=$(awk "BEGIN{print ${ms:-0}/1000}")
        ok=${ok:-0}
      fi
      echo "$cls,$i,$p,$ok,${t:-0},$soc,$lb,$nodes" >>"$out"
      tail -1 "$out"
    done
  done
done
