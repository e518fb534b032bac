# Ablation (issue 14): the LNS budget of m2m per allocation call. The paper gives the LNS 1 s of
# wall time per call; this project's default (and Tables II/III) is 100 iterations within 1 s.
# Variants: 0 iterations (A_initial alone), 10, 100 (= plain `m2m`), 1,000, and the paper's 1 s
# of wall time without an iteration cap (`m2m@wall1s`). Restricted and open at 30% and 90%,
# 40 robots, 8 simulated hours, 5 seeds, with nearest and central beside them.
#   build/bin/m2m compare results/ablation/lns_budget.json --baseline m2m
# Cost: m2m allocates in almost every tick, so `m2m@wall1s` spends ~1 s per tick: ~8 h of wall
# time per 28,800-tick run (160 h for its 20 runs). Its results depend on the machine's speed.
# It was not run at full length; configs/ablation_lns_wall_short.yaml runs it at 1,200 ticks.
# m2m, central (beta 3, 100 iterations) on restricted equal results/paper/table3.json's runs:
# copy that file to the output and run with --resume to reuse them.
name: ablation-lns-budget
output: results/ablation/lns_budget.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted, open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@iters0, m2m@iters10, m2m@iters1000, m2m@wall1s, nearest, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters0: {budget: {iterations: 0, time_limit_s: 1.0}}
  m2m@iters10: {budget: {iterations: 10, time_limit_s: 1.0}}
  m2m@iters1000: {budget: {iterations: 1000, time_limit_s: 1.0}}
  m2m@wall1s: {budget: {iterations: 9223372036854775807, time_limit_s: 1.0}}
