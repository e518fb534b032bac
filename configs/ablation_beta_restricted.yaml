# Ablation (issue 14): the sequence limit beta in {1, 2, 3} for m2m-wsku, and beta in {2, 3} for
# lns-pbs (its beta = 1 equals central: results/ablation/beta_m2m_restricted.json), on the
# restricted 27x50 layout at 30% and 90%, 40 robots, 8 simulated hours, 5 seeds, with the
# current planner (PBS on SIPP). m2m's own beta runs are results/ablation/beta_m2m_restricted.json
# (restricted) and open.json (open).
# Run seed by seed (as configs/ablation_open.yaml):
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_beta_restricted.yaml > /tmp/b_$s.yaml
#     build/bin/m2m run /tmp/b_$s.yaml -o /tmp/b_s$s.json; done
#   build/bin/m2m merge /tmp/b_s?.json -o results/ablation/beta_restricted.json
#   build/bin/m2m compare results/ablation/beta_restricted.json --baseline m2m-wsku
name: ablation-beta-restricted
output: results/ablation/beta_restricted.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m-wsku, m2m-wsku@beta1, m2m-wsku@beta2, lns-pbs, lns-pbs@beta2]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m-wsku@beta1: {beta: 1}
  m2m-wsku@beta2: {beta: 2}
  lns-pbs@beta2: {beta: 2}
