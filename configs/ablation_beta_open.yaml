# Ablation (issue 14): the sequence limit beta in {1, 2, 3} for m2m-wsku, and beta in {2, 3} for
# lns-pbs, on the open 27x50 layout at 30% and 90%, 40 robots, 8 simulated hours, 5 seeds, PBS on
# SIPP; the restricted twin is ablation_beta_restricted.yaml, m2m's own beta runs on open are in
# results/ablation/open.json (configs/ablation_open.yaml). lns-pbs at beta 3 is run again here
# (it is also in open.json) so that every variant pairs with its beta = 3 baseline in one file.
# Run in session 8 (results/ablation/beta_open.{json,md}), seed by seed:
#   for s in 1 2 3 4 5; do sed "s/^seeds: 5/seeds: [$s]/" configs/ablation_beta_open.yaml > /tmp/bo_$s.yaml
#     build/bin/m2m run /tmp/bo_$s.yaml -o /tmp/bo_s$s.json; done
#   build/bin/m2m merge /tmp/bo_s?.json -o results/ablation/beta_open.json
#   build/bin/m2m compare results/ablation/beta_open.json --baseline m2m-wsku
name: ablation-beta-open
output: results/ablation/beta_open.json
seeds: 5
ticks: 28800
sweep:
  map: [open]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m-wsku, m2m-wsku@beta1, m2m-wsku@beta2, lns-pbs, lns-pbs@beta2]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m-wsku@beta1: {beta: 1}
  m2m-wsku@beta2: {beta: 2}
  lns-pbs@beta2: {beta: 2}
