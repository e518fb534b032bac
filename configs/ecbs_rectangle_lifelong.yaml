# ECBS's rectangle reasoning in lifelong runs (docs/ECBS.md, "Rectangle reasoning"): the run of
# configs/ecbs_aisle_lifelong.yaml (restricted 27x50 at 30%, 40 robots, 6 seeds of one simulated
# hour, w = 1.2, the windowed fallback, aisle reasoning on) with rectangle reasoning on as well.
# Reproduce: build/bin/m2m run configs/ecbs_rectangle_lifelong.yaml -j 2, then
#   scripts/planner_summary.py results/planners/lifelong_ecbs_rectangle.json and
#   build/bin/m2m compare results/planners/lifelong_ecbs_aisle.json
#   results/planners/lifelong_ecbs_rectangle.json (the paired difference, by seed)
name: ecbs-rectangle-lifelong
output: results/planners/lifelong_ecbs_rectangle.json
seeds: 6
ticks: 3600
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m-wsku]
planner: {name: ecbs, fallback_window: 10, fallback_after: 10, aisle_reasoning: true,
          rectangle_reasoning: true}
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
