# ECBS's aisle reasoning in lifelong runs on the other two layouts of
# configs/planner_comparison_ecbs.yaml (docs/ECBS.md, "Aisle reasoning"): open_top and open at
# 30% density, 40 robots, 6 seeds of one simulated hour, w = 1.2 and the windowed fallback,
# with aisle reasoning on (the planner's default).
# Reproduce: build/bin/m2m run configs/ecbs_aisle_lifelong_open.yaml -j 2 and
#   build/bin/m2m run configs/ecbs_aisle_lifelong_open_off.yaml -j 2, then
#   scripts/planner_summary.py results/planners/lifelong_ecbs_aisle_open{,_off}.json
name: ecbs-aisle-lifelong-open
output: results/planners/lifelong_ecbs_aisle_open.json
seeds: 6
ticks: 3600
sweep:
  map: [open_top, open]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m-wsku]
planner: {name: ecbs, fallback_window: 10, fallback_after: 10, aisle_reasoning: true}
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
