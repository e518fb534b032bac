# The sweep scripts/slurm/test_slurm.sh runs through a real single-node Slurm (issue 6): small and
# deterministic (iteration budgets only, wall-clock limits far out of reach), 8 runs so that each of
# 4 shards gets 2.
name: slurm-tiny
seeds: [1, 2]
ticks: 300
sweep:
  map: [restricted]
  density: [0.3, 0.6]
  agents: [12]
  method: [nearest, m2m]
planner: {name: pbs, budget: {iterations: 100000, time_limit_s: 30}}
methods:
  m2m: {budget: {iterations: 10, time_limit_s: 30}}
