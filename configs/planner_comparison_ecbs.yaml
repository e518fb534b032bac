# The paper's PBS-vs-ECBS claim (Section IV-D; issue 11), one of three configs that differ only in
# the planner (pbs / ecbs / pp), since the planner is one top-level key per config, not a sweep
# dimension: M2M and M2M-wSKU on the three 27x50 layouts at 30% inventory density, 40 robots,
# 8 simulated hours, 5 seeds, every planner at its defaults (1 s of wall time per call), except
# ECBS's lifelong failure recovery, which is off by default (docs/PLANNERS.md, "Lifelong
# failures"): a full-horizon search that finds no plan within 10 high-level nodes gives way to a
# windowed search (conflicts within 10 ticks; the simulation replans when the window ends).
# fallback_after 10 rather than 50: measured in results/planners/lifelong.md, "ECBS in lifelong
# runs, session 7".
# Reproduce: build/bin/m2m run configs/planner_comparison_ecbs.yaml
# Compare the planners, paired by seed per method and map (pools the three files):
#   build/bin/m2m compare results/planners/lifelong_{pbs,ecbs,pp}.json --by planner --baseline pbs
name: planner-comparison-ecbs
output: results/planners/lifelong_ecbs.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted, open_top, open]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m-wsku]
planner: {name: ecbs, fallback_window: 10, fallback_after: 10}
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
