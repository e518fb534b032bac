# Ablation (issue 14): the LNS budgets too costly for 8-hour runs. 1,000 iterations per call cost
# ~30 ms (40 ms at 90%) against 3 ms for 100, i.e. ~15-20 min of CPU per 28,800-tick run, so they
# run here at 2,000 ticks (33 simulated minutes) beside m2m (100) and m2m@iters0 at the same
# length; restricted and open, 30% and 90%, 40 robots, 5 seeds. The paper's 1 s of wall time per
# call is configs/ablation_lns_wall_short.yaml (it costs 1 s per tick).
#   build/bin/m2m run configs/ablation_lns_long_budgets.yaml
#   build/bin/m2m compare results/ablation/lns_long_budgets.json --baseline m2m
name: ablation-lns-long-budgets
output: results/ablation/lns_long_budgets.json
seeds: 5
ticks: 2000
sweep:
  map: [restricted, open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@iters0, m2m@iters1000]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters0: {budget: {iterations: 0, time_limit_s: 1.0}}
  m2m@iters1000: {budget: {iterations: 1000, time_limit_s: 1.0}}
