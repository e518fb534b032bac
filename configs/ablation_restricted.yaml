# Ablation (issue 14) on the restricted 27x50 layout (the paper's Table III map): the LNS budget
# of m2m per allocation call in {0, 100 (= m2m) iterations} beside lns-pbs and central, 30% and 90%,
# 40 robots, 8 simulated hours, 5 seeds, with the current planner (PBS on SIPP, branching on the
# last conflict). Run in session 8: results/ablation/restricted.{json,md}; its m2m and lns-pbs
# runs give the explanatory metrics of the beta = 3 methods for all 5 seeds. The older files
# results/ablation/beta_m2m_restricted.json and lns_budget_m2m_restricted.json hold the beta and
# the 0/10-iteration runs made at commit b1dba67 (space-time A*, earliest conflict), each file
# paired within itself. 1,000 iterations cost ~30-50 ms per call (~25 min of CPU per run):
# configs/ablation_lns_1000_full.yaml; 1 s of wall time, shorter: ablation_lns_wall_short.yaml.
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
