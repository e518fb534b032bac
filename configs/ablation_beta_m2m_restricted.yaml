# The part of configs/ablation_beta.yaml that was run (issue 14; CPU time was short): beta in
# {1, 2, 3} for m2m (and lns-pbs@beta1, added last) on the restricted map at 30% and 90%, with
# nearest beside it and the
# beta = 3 runs of m2m, m2m-wsku, lns-pbs and central reused from results/paper/table3.json:
#   cp results/paper/table3.json results/ablation/beta_m2m_restricted.json
#   nice -n 10 build/bin/m2m run configs/ablation_beta_m2m_restricted.yaml --resume -j 1
#   build/bin/m2m compare results/ablation/beta_m2m_restricted.json --baseline m2m
# Settings equal configs/ablation_beta.yaml, so its runs can seed that sweep with --resume.
name: ablation-beta-m2m-restricted
output: results/ablation/beta_m2m_restricted.json
seeds: 5
ticks: 28800
sweep:
  map: [restricted]
  density: [0.3, 0.9]
  agents: [40]
  method: [m2m, m2m@beta1, m2m@beta2, nearest, m2m-wsku, lns-pbs, central, lns-pbs@beta1]
planner: pbs
tasks: {release_per_tick: 4, max_active: 120, skus: 30}
methods:
  m2m@beta1: {beta: 1}
  m2m@beta2: {beta: 2}
  lns-pbs@beta1: {beta: 1}
