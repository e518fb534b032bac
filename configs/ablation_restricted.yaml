# Ablation (issue 14) on the restricted 27x50 layout (the paper's Table III map): the LNS budget
# of m2m per allocation call in {0, 100 (= m2m) iterations} beside lns-pbs and central, 30% and 90%,
# 40 robots, 8 simulated hours, 5 seeds, with the current planner (PBS on SIPP, branching on the
# last conflict). NOT RUN YET (CPU ran out in session 5). results/ablation/beta_m2m_restricted.json
# and lns_budget_m2m_restricted.json hold the beta and the 0/10-iteration runs made at commit b1dba67 (space-time A*, earliest
# conflict), each file paired within itself. Its m2m and lns-pbs runs also give the explanatory
# metrics of the beta = 3 methods for all 5 seeds. 1,000 iterations cost ~30 ms per call (~15 min
# of CPU per run): configs/ablation_lns_long_budgets.yaml runs them, and 1 s of wall time, shorter.
# Run seed by seed (as configs/ablation_open.yaml):
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_restricted.yaml > /tmp/r_$s.yaml
#     build/bin/m2m run /tmp/r_$s.yaml -o /tmp/r_s$s.json; done
#   build/bin/m2m merge /tmp/r_s?.json -o results/ablation/restricted.json
#   build/bin/m2m compare results/ablation/restricted.json --baseline m2m
name: ablation-restricted
output: results/ablation/restricted.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@iters0, lns-pbs, central]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@iters0: {budget: {iterations: 0, time_limit_s: 1.0}}
