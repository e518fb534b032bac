# The LNS budget of m2m on the restricted map at 30%, 0 / 10 / 100 iterations per call (a part of
# configs/ablation_lns_budget.yaml; 1,000 iterations: configs/ablation_lns_1000_full.yaml), with
# the 100-iteration runs (plain `m2m`) reused from results/paper/table2.json:
#   cp results/paper/table2.json results/ablation/lns_budget_m2m_restricted.json
#   nice -n 10 build/bin/m2m run configs/ablation_lns_budget_m2m_restricted.yaml --resume -j 1
#   build/bin/m2m compare results/ablation/lns_budget_m2m_restricted.json --baseline m2m
name: ablation-lns-budget-m2m-restricted
output: results/ablation/lns_budget_m2m_restricted.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3]
  agents: [40]
  method: [m2m, m2m@iters0, m2m@iters10]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters0: {budget: {iterations: 0, time_limit_s: 1.0}}
  m2m@iters10: {budget: {iterations: 10, time_limit_s: 1.0}}
